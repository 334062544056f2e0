#include "shader/compile_hints.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include <fmt/format.h>

#include "shader/glsl_tokens.hpp"
#include "shader/source_rewriter.hpp"

namespace glint {
namespace {

// glslang's "'' : syntax error, ..." (parse_info_log leaves "syntax error, ...")
// or "'vec3' : syntax error" ("vec3: syntax error"): the token, "" when unnamed.
bool is_syntax_error(std::string_view message, std::string_view& token) {
    if (message.starts_with("syntax error")) {
        token = {};
        return true;
    }
    const size_t at = message.find(": syntax error");
    if (at == std::string_view::npos || at == 0) return false;
    token = message.substr(0, at);
    return true;
}

bool ends_a_statement(const Token& t) { return t.is(";") || t.is("{") || t.is("}") || t.is(","); }

}  // namespace

void add_missing_semicolon_hints(std::vector<Diagnostic>& diagnostics, const ShaderFile& file,
                                 const FirstErrorLine& first_error_line) {
    const TokenizedSource src = tokenize_glsl(file.text);
    if (std::any_of(src.directives.begin(), src.directives.end(), [](const Directive& d) { return d.name == "line"; }))
        return;
    // The code's own tokens: a directive's do not end statements.
    std::vector<const Token*> code;
    for (const Token& t : src.tokens)
        if (t.directive < 0) code.push_back(&t);
    for (Diagnostic& d : diagnostics) {
        if (d.severity != "error" || d.line <= 0 || d.file != file.name || !d.hint.empty()) continue;
        std::string_view token;
        if (!is_syntax_error(d.message, token)) continue;
        // The first syntax error only, hint or not: what follows it may be its echo.
        const int line = d.line + file.prelude_lines;  // as glslang counts, in the text it saw
        const auto first = std::find_if(code.begin(), code.end(), [&](const Token* t) { return t->line >= line; });
        if (first == code.end() || first == code.begin() || (*first)->line != line) return;
        if (!token.empty() && (*first)->spelling != token) return;
        const Token& before = **(first - 1);
        if (ends_a_statement(before) || before.line <= file.prelude_lines) return;
        SourceRewriter fixed(file.text);
        fixed.insert_after(before, ";");
        const int still = first_error_line(fixed.result());
        if (still != 0 && still <= line) return;
        d.hint = fmt::format("line {} may be missing a ';'", before.line - file.prelude_lines);
        return;
    }
}

namespace {

bool uses_any(const TokenizedSource& src, std::initializer_list<std::string_view> names) {
    return std::any_of(src.tokens.begin(), src.tokens.end(), [&](const Token& t) {
        return t.kind == TokenKind::identifier && std::find(names.begin(), names.end(), t.spelling) != names.end();
    });
}

// `in TYPE NAME` (or `in highp TYPE NAME`) at the start of a statement, NAME one of `names`.
bool declares_input(const TokenizedSource& src, std::initializer_list<std::string_view> names) {
    for (size_t i = 0; i + 2 < src.tokens.size(); ++i) {
        const Token& t = src.tokens[i];
        if (!t.is("in") || t.directive >= 0) continue;
        for (size_t j = i + 2; j < std::min(src.tokens.size(), i + 4); ++j)
            if (std::find(names.begin(), names.end(), src.tokens[j].spelling) != names.end() &&
                j + 1 < src.tokens.size() && src.tokens[j + 1].is(";"))
                return true;
    }
    return false;
}

// A statement `out vec4 NAME;` and a `precision ... float;`: a WebGL 2 fragment shader's opening.
bool fragment_opening(const TokenizedSource& src) {
    bool out_vec4 = false, precision = false;
    for (size_t i = 0; i + 1 < src.tokens.size(); ++i) {
        if (src.tokens[i].is("out") && src.tokens[i + 1].is("vec4")) out_vec4 = true;
        if (src.tokens[i].is("precision")) precision = true;
    }
    return out_vec4 && precision;
}

// The student's own tokens: a convention's prelude declares vertex attributes of its own.
TokenizedSource student_tokens(const ShaderFile& file) {
    TokenizedSource src = tokenize_glsl(file.text);
    std::erase_if(src.tokens, [&](const Token& t) { return t.line <= file.prelude_lines; });
    return src;
}

}  // namespace

bool looks_like_fragment_shader(const ShaderFile& file) {
    const TokenizedSource src = student_tokens(file);
    if (uses_any(src, {"gl_FragCoord", "gl_FragColor", "gl_FragData", "gl_FrontFacing", "gl_PointCoord",
                       "gl_FragDepth", "discard", "dFdx", "dFdy", "fwidth"}))
        return true;
    return fragment_opening(src) && !uses_any(src, {"gl_Position"});
}

bool looks_like_vertex_shader(const ShaderFile& file) {
    const TokenizedSource src = student_tokens(file);
    if (uses_any(src, {"gl_Position", "gl_VertexID", "gl_InstanceID", "gl_PointSize", "attribute"})) return true;
    return declares_input(src, {"vertexPosition", "aPosition", "a_position", "position", "aVertexPosition",
                                "vertexNormal", "aNormal", "a_normal"});
}

void add_swapped_files_hint(std::vector<Diagnostic>& diagnostics, const ShaderPair& pair) {
    const auto first_error = std::find_if(diagnostics.begin(), diagnostics.end(),
                                          [](const Diagnostic& d) { return d.severity == "error"; });
    if (first_error == diagnostics.end()) return;
    if (!looks_like_fragment_shader(pair.vertex) || !looks_like_vertex_shader(pair.fragment)) return;
    // And the other way round they do not: a pair that looks like both in each file is no evidence.
    if (looks_like_vertex_shader(pair.vertex) || looks_like_fragment_shader(pair.fragment)) return;
    first_error->hint = fmt::format("the files look swapped: {} looks like a fragment shader and {} like a vertex shader",
                                    pair.vertex.name, pair.fragment.name);
}

}  // namespace glint
