#pragma once
// Just enough XML to test a report without an XML library: well-formedness
// (nesting, quoted attributes, entity references, no raw '<' or '&' in text)
// and a flat list of the elements with their attributes.
#include <map>
#include <string>
#include <vector>

namespace glint::test {

struct XmlElement {
    std::string name;
    std::map<std::string, std::string> attrs;  // values with entities decoded
    std::string text;                          // character data directly inside (decoded)
    std::string parent;
    int depth = 0;
};

struct XmlParse {
    bool ok = false;
    std::string error;
    std::vector<XmlElement> elements;  // document order
};

inline std::string xml_decode(const std::string& s, std::string* error) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '<') { *error = "raw '<' in character data"; return out; }
        if (s[i] != '&') { out += s[i]; continue; }
        const size_t semi = s.find(';', i);
        if (semi == std::string::npos) { *error = "unterminated entity"; return out; }
        const std::string ent = s.substr(i + 1, semi - i - 1);
        if (ent == "lt") out += '<';
        else if (ent == "gt") out += '>';
        else if (ent == "amp") out += '&';
        else if (ent == "quot") out += '"';
        else if (ent == "apos") out += '\'';
        else if (ent.size() > 1 && ent[0] == '#') out += char(std::stoi(ent.substr(1)));
        else { *error = "unknown entity &" + ent + ";"; return out; }
        i = semi;
    }
    return out;
}

inline XmlParse parse_xml(const std::string& x) {
    XmlParse p;
    std::vector<size_t> stack;  // indices into elements
    size_t i = 0;
    if (x.rfind("<?xml", 0) == 0) i = x.find("?>") + 2;
    const auto fail = [&](const std::string& why) { p.error = why + " at offset " + std::to_string(i); return p; };
    while (i < x.size()) {
        const size_t lt = x.find('<', i);
        const std::string text = x.substr(i, (lt == std::string::npos ? x.size() : lt) - i);
        std::string err;
        const std::string decoded = xml_decode(text, &err);
        if (!err.empty()) return fail(err);
        if (!stack.empty()) p.elements[stack.back()].text += decoded;
        else if (text.find_first_not_of(" \n\r\t") != std::string::npos) return fail("text outside the root");
        if (lt == std::string::npos) break;
        i = lt;
        const size_t gt = x.find('>', i);
        if (gt == std::string::npos) return fail("unterminated tag");
        std::string tag = x.substr(i + 1, gt - i - 1);
        i = gt + 1;
        if (!tag.empty() && tag[0] == '/') {
            if (stack.empty() || p.elements[stack.back()].name != tag.substr(1)) return fail("mismatched </" + tag.substr(1) + ">");
            stack.pop_back();
            continue;
        }
        const bool self_closing = !tag.empty() && tag.back() == '/';
        if (self_closing) tag.pop_back();
        XmlElement e;
        size_t k = tag.find_first_of(" \n\t");
        e.name = tag.substr(0, k);
        if (e.name.empty()) return fail("empty tag name");
        while (k != std::string::npos && k < tag.size()) {
            k = tag.find_first_not_of(" \n\t", k);
            if (k == std::string::npos) break;
            const size_t eq = tag.find('=', k);
            if (eq == std::string::npos || eq + 1 >= tag.size() || tag[eq + 1] != '"') return fail("unquoted attribute in <" + e.name + ">");
            const size_t close = tag.find('"', eq + 2);
            if (close == std::string::npos) return fail("unterminated attribute");
            const std::string name = tag.substr(k, eq - k);
            const std::string raw = tag.substr(eq + 2, close - eq - 2);
            if (raw.find('<') != std::string::npos) return fail("'<' in an attribute value");
            const std::string value = xml_decode(raw, &err);
            if (!err.empty()) return fail(err);
            if (e.attrs.count(name)) return fail("duplicate attribute " + name);
            e.attrs[name] = value;
            k = close + 1;
        }
        if (stack.empty() && !p.elements.empty()) return fail("second root element");
        e.depth = int(stack.size());
        e.parent = stack.empty() ? "" : p.elements[stack.back()].name;
        p.elements.push_back(e);
        if (!self_closing) stack.push_back(p.elements.size() - 1);
    }
    if (!stack.empty()) return fail("unclosed <" + p.elements[stack.back()].name + ">");
    p.ok = !p.elements.empty();
    return p;
}

// The parsed elements with this name, in document order.
inline std::vector<XmlElement> named(const XmlParse& p, const std::string& name) {
    std::vector<XmlElement> out;
    for (const auto& e : p.elements)
        if (e.name == name) out.push_back(e);
    return out;
}

}  // namespace glint::test
