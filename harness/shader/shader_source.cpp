#include "shader/shader_source.hpp"

#include <algorithm>
#include <climits>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "shader/glsl_tokens.hpp"
#include "util/error.hpp"
#include "util/input_limits.hpp"

namespace glint {

std::string GlslVersion::str() const { return es && number != 100 ? fmt::format("{} es", number) : fmt::format("{}", number); }

namespace {

// Hand-written scanning for the info logs (and glsl_tokens for the directive),
// never std::regex: its backtracking recursion overflowed the stack on a
// 100,000-character line.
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


}  // namespace

GlslVersion detect_version(const std::string& text) {
    // #version counts only as the first token (comments and line ends as the
    // preprocessor reads them: a CR-only file, a continuation).
    const TokenizedSource src = tokenize_glsl(text);
    GlslVersion v;
    if (src.tokens.empty()) return v;
    const Directive* d = src.directive_of(src.tokens.front());
    if (!d || d->name != "version" || d->end_token < d->first_token + 3) return v;
    const Token& number = src.tokens[d->first_token + 2];
    if (number.kind != TokenKind::number || !is_digit(number.spelling[0])) return v;
    size_t p = 0;
    // A number past any GLSL version saturates; glslang then rejects the directive.
    v.number = read_int(number.spelling, p);
    std::string_view profile;
    if (d->end_token > d->first_token + 3 && src.tokens[d->first_token + 3].kind == TokenKind::identifier)
        profile = src.tokens[d->first_token + 3].spelling;
    v.es = v.number == 100 || profile == "es";
    return v;
}

std::string Diagnostic::format() const {
    std::string where = file.empty() ? "" : (line > 0 ? fmt::format("{}:{}: ", file, line) : file + ": ");
    std::string out = fmt::format("{}{}: {} ({})", where, severity, message, origin);
    if (!quoted.empty()) out += fmt::format("\n    {} | {}", line, quoted);
    if (!hint.empty()) out += fmt::format("\n    hint: {}", hint);
    return out;
}

namespace {

// A file's lines, indexed on first use: one pass over the text however many
// diagnostics quote it (40,000 warnings on a 4 MiB shader).
class SourceLines {
public:
    explicit SourceLines(const ShaderFile& file) : file_(file) {}

    std::string quote(int line) {
        if (!index_) index_.emplace(file_.text);
        std::string s(index_->line(line));
        while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
        return s;
    }

    // Whether a #line directive follows the prelude: the numbers a compiler
    // reports are then the student's own (the convention shifted them past
    // the prelude), not places in the text to quote.
    bool renumbered() {
        if (!renumbered_) {
            const TokenizedSource src = tokenize_glsl(file_.text);
            renumbered_ = std::any_of(src.directives.begin(), src.directives.end(), [&](const Directive& d) {
                return d.name == "line" && d.line > file_.prelude_lines;
            });
        }
        return *renumbered_;
    }

private:
    const ShaderFile& file_;
    std::optional<LineIndex> index_;
    std::optional<bool> renumbered_;
};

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
    std::optional<SourceLines> lines;
    if (file) lines.emplace(*file);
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
        if (file && d.line > 0 && lines->renumbered()) {
            d.file = file->name;
            d.line = std::max(0, d.line - file->prelude_lines);
        } else if (file && d.line > 0 && d.line <= file->prelude_lines) {
            d.file = file->name + " (the convention's prelude)";
            d.quoted = lines->quote(d.line);
        } else if (file && d.line > 0) {
            d.file = file->name;
            d.quoted = lines->quote(d.line);
            d.line -= file->prelude_lines;
        } else if (file) {
            d.file = file->name;
        }
        out.push_back(std::move(d));
    }
    return out;
}

std::string student_line(const ShaderFile& file, int line) { return SourceLines(file).quote(line + file.prelude_lines); }

void quote_student_lines(std::vector<Diagnostic>& diagnostics, const ShaderPair& compiled) {
    SourceLines lines[2] = {SourceLines(compiled.vertex), SourceLines(compiled.fragment)};
    for (auto& d : diagnostics) {
        if (d.line <= 0) continue;
        for (int s = 0; s < 2; ++s) {
            const ShaderFile& f = s == 0 ? compiled.vertex : compiled.fragment;
            if (d.file != f.name) continue;
            d.quoted = lines[s].renumbered() ? std::string() : lines[s].quote(d.line + f.prelude_lines);
        }
    }
}

ShaderFile read_shader_file(const std::string& path) {
    std::string text = read_capped_file(path, kMaxShaderBytes, "shader file");
    // Editors on Windows save UTF-8 with a byte-order mark, which no browser
    // editor would pass on to WebGL: it is not part of the shader.
    if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
    return {path, std::move(text)};
}

}  // namespace glint
