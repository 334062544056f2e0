#include "shader/shader_source.hpp"

#include <algorithm>
#include <climits>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "util/error.hpp"
#include "util/input_limits.hpp"

namespace glint {

std::string GlslVersion::str() const { return es && number != 100 ? fmt::format("{} es", number) : fmt::format("{}", number); }

namespace {

// Hand-written scanning for the directive and the info logs, never std::regex:
// its backtracking recursion overflowed the stack on a 100,000-character line.
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Digits at s[i...] as an int, saturating at INT_MAX (a line or version
// number of 99999999999 is nonsense to report, not a reason to throw).
int read_int(std::string_view s, size_t& i) {
    long long v = 0;
    while (i < s.size() && is_digit(s[i])) {
        v = std::min<long long>(v * 10 + (s[i] - '0'), INT_MAX);
        ++i;
    }
    return int(v);
}

size_t skip_blanks(std::string_view s, size_t i) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    return i;
}

}  // namespace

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
    if (i >= text.size() || text[i] != '#') return v;
    // #[ \t]*version[ \t]+DIGITS([ \t]+PROFILE)?
    const std::string_view line = std::string_view(text).substr(i, text.find('\n', i) - i);
    size_t p = skip_blanks(line, 1);
    if (line.compare(p, 7, "version") != 0) return v;
    p += 7;
    const size_t digits = skip_blanks(line, p);
    if (digits == p || digits >= line.size() || !is_digit(line[digits])) return v;
    p = digits;
    // A number past any GLSL version saturates; glslang then rejects the directive.
    v.number = read_int(line, p);
    std::string_view profile;
    const size_t word = skip_blanks(line, p);
    if (word > p) {
        size_t e = word;
        while (e < line.size() && (std::isalnum(static_cast<unsigned char>(line[e])) || line[e] == '_')) ++e;
        profile = line.substr(word, e - word);
    }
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

namespace {

// Mesa: "0:12(5): error: `x' undeclared" -> line 12, "error", "`x' undeclared".
bool match_mesa(std::string_view line, Diagnostic& d) {
    size_t i = 0;
    const size_t first = i;
    while (i < line.size() && is_digit(line[i])) ++i;
    if (i == first || i >= line.size() || line[i] != ':') return false;
    const size_t line_start = ++i;
    const int number = read_int(line, i);
    if (i == line_start || i >= line.size() || line[i] != '(') return false;
    const size_t col_start = ++i;
    while (i < line.size() && is_digit(line[i])) ++i;
    if (i == col_start || line.compare(i, 3, "): ") != 0) return false;
    i += 3;
    for (const char* severity : {"error", "warning"}) {
        const std::string_view sv(severity);
        if (line.compare(i, sv.size(), sv) == 0 && line.compare(i + sv.size(), 2, ": ") == 0) {
            d.line = number;
            d.severity = severity;
            d.message = trim(std::string(line.substr(i + sv.size() + 2)));
            return true;
        }
    }
    return false;
}

// glslang: "ERROR: name:12: 'x' : undeclared identifier". The file name ends at
// the first ":DIGITS: " (a project's shader names contain colons:
// "shaderlab.json:Model/base.frag"); without one the line carries no location.
bool match_glslang(std::string_view line, Diagnostic& d) {
    size_t i = 0;
    if (line.compare(0, 7, "ERROR: ") == 0) {
        d.severity = "error";
        i = 7;
    } else if (line.compare(0, 9, "WARNING: ") == 0) {
        d.severity = "warning";
        i = 9;
    } else {
        return false;
    }
    std::string_view rest = line.substr(i);
    for (size_t colon = rest.find(':'); colon != std::string_view::npos; colon = rest.find(':', colon + 1)) {
        size_t j = colon + 1;
        const int number = read_int(rest, j);
        if (j > colon + 1 && rest.compare(j, 2, ": ") == 0) {
            d.line = number;
            rest = rest.substr(j + 2);
            break;
        }
    }
    d.message = trim(std::string(rest));
    return true;
}

// glslang writes "'token' : message"; say "token: message", or just the message.
std::string without_token_quotes(const std::string& message) {
    if (message.empty() || message[0] != '\'') return message;
    const size_t close = message.find('\'', 1);
    if (close == std::string::npos || message.compare(close, 3, "' :") != 0) return message;
    size_t after = close + 3;
    if (after >= message.size() || !std::isspace(static_cast<unsigned char>(message[after]))) return message;
    while (after < message.size() && std::isspace(static_cast<unsigned char>(message[after]))) ++after;
    const std::string token = message.substr(1, close - 1);
    const std::string text = message.substr(after);
    return token.empty() ? text : token + ": " + text;
}

}  // namespace

std::vector<Diagnostic> parse_info_log(const std::string& log, const ShaderFile* file, const std::string& origin) {
    std::vector<Diagnostic> out;
    std::istringstream in(log);
    std::string raw;
    while (std::getline(in, raw)) {
        std::string line = trim(raw);
        if (line.empty()) continue;
        Diagnostic d;
        d.origin = origin;
        if (match_mesa(line, d)) {
        } else if (match_glslang(line, d)) {
            // glslang's summary line ("N compilation errors. No code generated.") says nothing new.
            if (d.message.find("compilation errors.") != std::string::npos ||
                d.message.find("compilation error.") != std::string::npos)
                continue;
            d.message = without_token_quotes(d.message);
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
    std::string text = read_capped_file(path, kMaxShaderBytes, "shader file");
    // Editors on Windows save UTF-8 with a byte-order mark, which no browser
    // editor would pass on to WebGL: it is not part of the shader.
    if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
    return {path, std::move(text)};
}

}  // namespace glint
