#include "shader/shader_source.hpp"

#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "util/error.hpp"

namespace glint {

std::string GlslVersion::str() const { return es && number != 100 ? fmt::format("{} es", number) : fmt::format("{}", number); }

GlslVersion detect_version(const std::string& text) {
    // #version must come before anything but comments and whitespace; find the first token.
    size_t i = 0;
    while (i < text.size()) {
        if (std::isspace(static_cast<unsigned char>(text[i]))) { ++i; continue; }
        if (text.compare(i, 2, "//") == 0) { i = text.find('\n', i); if (i == std::string::npos) break; continue; }
        if (text.compare(i, 2, "/*") == 0) { i = text.find("*/", i + 2); if (i == std::string::npos) break; i += 2; continue; }
        break;
    }
    GlslVersion v;
    if (i >= text.size() || text.compare(i, 1, "#") != 0) return v;
    static const std::regex version_re(R"(^#[ \t]*version[ \t]+(\d+)(?:[ \t]+(\w+))?)");
    std::smatch m;
    const std::string line = text.substr(i, text.find('\n', i) - i);
    if (!std::regex_search(line, m, version_re)) return v;
    v.number = std::stoi(m[1]);
    const std::string profile = m[2].matched ? m[2].str() : "";
    v.es = v.number == 100 || profile == "es";
    return v;
}

std::string Diagnostic::format() const {
    std::string where = file.empty() ? "" : (line > 0 ? fmt::format("{}:{}: ", file, line) : file + ": ");
    std::string out = fmt::format("{}{}: {} ({})", where, severity, message, origin);
    if (!quoted.empty()) out += fmt::format("\n    {} | {}", line, quoted);
    return out;
}

namespace {

std::string source_line(const ShaderFile& file, int line) {
    std::istringstream in(file.text);
    std::string s;
    for (int i = 1; std::getline(in, s); ++i)
        if (i == line) {
            while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
            return s;
        }
    return {};
}

std::string trim(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    size_t b = 0;
    while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    return s.substr(b);
}

}  // namespace

std::vector<Diagnostic> parse_info_log(const std::string& log, const ShaderFile* file, const std::string& origin) {
    // glslang: "ERROR: name:12: 'x' : undeclared identifier"; Mesa: "0:12(5): error: `x' undeclared".
    // The file name is matched lazily: a project's shader names contain colons
    // ("shaderlab.json:Model/base.frag").
    static const std::regex glslang_re(R"(^(ERROR|WARNING): (?:(.*?):(\d+): )?(.*)$)");
    static const std::regex mesa_re(R"(^(?:\d+):(\d+)\((\d+)\): (error|warning): (.*)$)");
    std::vector<Diagnostic> out;
    std::istringstream in(log);
    std::string raw;
    while (std::getline(in, raw)) {
        std::string line = trim(raw);
        if (line.empty()) continue;
        std::smatch m;
        Diagnostic d;
        d.origin = origin;
        if (std::regex_match(line, m, mesa_re)) {
            d.line = std::stoi(m[1]);
            d.severity = m[3];
            d.message = trim(m[4]);
        } else if (std::regex_match(line, m, glslang_re)) {
            d.severity = m[1] == "ERROR" ? "error" : "warning";
            if (m[3].matched) d.line = std::stoi(m[3]);
            d.message = trim(m[4]);
            // glslang's summary line ("N compilation errors. No code generated.") says nothing new.
            if (d.message.find("compilation errors.") != std::string::npos ||
                d.message.find("compilation error.") != std::string::npos)
                continue;
            // glslang writes "'token' : message"; say "token: message", or just the message.
            static const std::regex token_re(R"(^'([^']*)' :\s+(.*)$)");
            std::smatch t;
            if (std::regex_match(d.message, t, token_re))
                d.message = t[1].length() ? t[1].str() + ": " + t[2].str() : t[2].str();
        } else if (line.find("error") != std::string::npos || line.find("ERROR") != std::string::npos) {
            d.severity = "error";
            d.message = line.rfind("error: ", 0) == 0 ? line.substr(7) : line;
        } else {
            continue;  // informational chatter
        }
        if (file && d.line > 0 && d.line <= file->prelude_lines) {
            d.file = file->name + " (the convention's prelude)";
            d.quoted = source_line(*file, d.line);
        } else if (file && d.line > 0) {
            d.file = file->name;
            d.quoted = source_line(*file, d.line);
            d.line -= file->prelude_lines;
        } else if (file) {
            d.file = file->name;
        }
        out.push_back(std::move(d));
    }
    return out;
}

std::string student_line(const ShaderFile& file, int line) { return source_line(file, line + file.prelude_lines); }

ShaderFile read_shader_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot read shader file", path));
    std::ostringstream ss;
    ss << in.rdbuf();
    return {path, ss.str()};
}

}  // namespace glint
