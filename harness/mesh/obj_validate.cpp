#include "mesh/obj_validate.hpp"

#include <array>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "util/error.hpp"

namespace glint {
namespace {

// tinyobjloader ends a line at \n, \r or \r\n.
std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    size_t start = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\n' && text[i] != '\r') continue;
        lines.push_back(text.substr(start, i - start));
        if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        start = i + 1;
    }
    if (start < text.size()) lines.push_back(text.substr(start));
    return lines;
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_blank(line[i])) ++i;
        const size_t b = i;
        while (i < line.size() && !is_blank(line[i])) ++i;
        if (i > b) out.push_back(line.substr(b, i - b));
    }
    return out;
}

enum Attr { position, texcoord, normal };
constexpr std::array<const char*, 3> kAttrNames{"vertex", "texture coordinate", "normal"};
constexpr std::array<const char*, 3> kAttrPlurals{"vertices", "texture coordinates", "normals"};
constexpr std::array<const char*, 3> kAttrKeywords{"v", "vt", "vn"};

struct Checker {
    const std::string& name;
    size_t line_no = 0;
    std::array<int64_t, 3> total{};  // over the whole file: tinyobjloader resolves positive indices at the end
    std::array<int64_t, 3> so_far{};  // up to this line: negative (relative) indices count back from here

    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(fmt::format("{}:{}: {}", name, line_no, message));
    }

    // One index of a face vertex: [+-]digits, not zero, naming an element that exists.
    void check_index(std::string_view s, Attr attr, std::string_view vertex) const {
        if (s.empty()) fail(fmt::format("malformed face vertex \"{}\": the {} index is empty", vertex, kAttrNames[attr]));
        size_t i = 0;
        const bool negative = s[0] == '-';
        if (s[0] == '-' || s[0] == '+') ++i;
        if (i == s.size()) fail(fmt::format("malformed face vertex \"{}\"", vertex));
        int64_t value = 0;
        for (; i < s.size(); ++i) {
            if (s[i] < '0' || s[i] > '9')
                fail(fmt::format("malformed face vertex \"{}\": {} index \"{}\" is not an integer", vertex,
                                 kAttrNames[attr], s));
            value = value * 10 + (s[i] - '0');
            if (value > INT32_MAX) fail(fmt::format("face {} index {} is out of range", kAttrNames[attr], s));
        }
        if (value == 0) fail(fmt::format("face {} index 0 in \"{}\": OBJ indices count from 1", kAttrNames[attr], vertex));
        const int64_t available = negative ? so_far[attr] : total[attr];
        if (value > available)
            fail(fmt::format("face {} index {} is out of range: the file has {} {} {}", kAttrNames[attr], s, available,
                             available == 1 ? kAttrNames[attr] : kAttrPlurals[attr],
                             negative ? "before this line" : "in all"));
    }

    // i, i/j, i//k or i/j/k.
    void check_face_vertex(std::string_view v) const {
        std::vector<std::string_view> parts;
        size_t b = 0;
        for (size_t i = 0; i <= v.size(); ++i)
            if (i == v.size() || v[i] == '/') {
                parts.push_back(v.substr(b, i - b));
                b = i + 1;
            }
        if (parts.size() > 3) fail(fmt::format("malformed face vertex \"{}\": more than three indices", v));
        check_index(parts[0], position, v);
        if (parts.size() >= 2 && !(parts.size() == 3 && parts[1].empty())) check_index(parts[1], texcoord, v);
        if (parts.size() == 3) check_index(parts[2], normal, v);
    }

    void check_values(const std::vector<std::string_view>& w, Attr attr) const {
        for (size_t i = 1; i < w.size(); ++i) {
            const std::string s(w[i]);
            char* end = nullptr;
            errno = 0;
            const double d = std::strtod(s.c_str(), &end);
            // tinyobjloader stores floats: anything beyond FLT_MAX becomes infinity there.
            if (end != s.c_str() && (!std::isfinite(d) || std::fabs(d) > FLT_MAX))
                fail(fmt::format("{} value {} is not a finite float", kAttrNames[attr], s));
        }
    }
};

bool keyword_is(const std::vector<std::string_view>& w, const char* keyword) { return !w.empty() && w[0] == keyword; }

}  // namespace

void validate_obj_text(std::string_view text, const std::string& name) {
    const std::vector<std::string_view> lines = split_lines(text);
    Checker c{name};
    for (size_t n = 0; n < lines.size(); ++n) {
        const std::vector<std::string_view> w = words(lines[n]);
        for (int a = 0; a < 3; ++a)
            if (keyword_is(w, kAttrKeywords[size_t(a)])) ++c.total[size_t(a)];
    }
    for (size_t n = 0; n < lines.size(); ++n) {
        c.line_no = n + 1;
        if (lines[n].find('\0') != std::string_view::npos) c.fail("a NUL byte: not an OBJ text file");
        const std::vector<std::string_view> w = words(lines[n]);
        if (w.empty() || w[0][0] == '#') continue;
        for (int a = 0; a < 3; ++a)
            if (keyword_is(w, kAttrKeywords[size_t(a)])) {
                c.check_values(w, Attr(a));
                ++c.so_far[size_t(a)];
            }
        if (keyword_is(w, "f")) {
            if (w.size() < 4) c.fail(fmt::format("a face needs at least three vertices, this one has {}", w.size() - 1));
            for (size_t i = 1; i < w.size(); ++i) c.check_face_vertex(w[i]);
        }
    }
}

}  // namespace glint
