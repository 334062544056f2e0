#include "shader/convention.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "shader/glsl_tokens.hpp"
#include "shader/source_rewriter.hpp"

namespace glint {
namespace {

// three.js r150+ (WebGLProgram.js), ShaderMaterial on WebGL 2 at the default
// "highp" precision: the version line, the GLSL ES 3.00 defines, then the
// built-ins the prelude declares. Only what a lighting shader can use is kept.
constexpr std::string_view kThreeVertex =
    "#version 300 es\n"
    "#define attribute in\n"
    "#define varying out\n"
    "#define texture2D texture\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform mat4 modelMatrix;\n"
    "uniform mat4 modelViewMatrix;\n"
    "uniform mat4 projectionMatrix;\n"
    "uniform mat4 viewMatrix;\n"
    "uniform mat3 normalMatrix;\n"
    "uniform vec3 cameraPosition;\n"
    "uniform bool isOrthographic;\n"
    "attribute vec3 position;\n"
    "attribute vec3 normal;\n"
    "attribute vec2 uv;\n";

constexpr std::string_view kThreeFragmentHead =
    "#version 300 es\n"
    "#define varying in\n";
// Only without glslVersion: THREE.GLSL3, where the student declares an output of their own.
constexpr std::string_view kThreeFragColor =
    "layout(location = 0) out highp vec4 pc_fragColor;\n"
    "#define gl_FragColor pc_fragColor\n";
constexpr std::string_view kThreeFragmentTail =
    "#define texture2D texture\n"
    "#define textureCube texture\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform mat4 viewMatrix;\n"
    "uniform vec3 cameraPosition;\n"
    "uniform bool isOrthographic;\n";

// A decimal #line number glslang and Mesa both read as written (no octal
// leading zero, no macro), short enough that adding the prelude cannot overflow.
bool plain_line_number(const Token& t) {
    if (t.kind != TokenKind::number || t.spelling.empty() || t.spelling.size() > 9) return false;
    if (t.spelling.size() > 1 && t.spelling[0] == '0') return false;
    return std::all_of(t.spelling.begin(), t.spelling.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The student's text as it goes after a prelude of `prelude_lines` lines.
// three.js writes #version itself: the student's own, where a compiler takes
// one (before any other token), becomes blank lines; a #version anywhere else
// stays, for the compiler to reject as it rejects it in the browser. A
// `#line N` becomes `#line N+prelude_lines`, so that what the compiler then
// reports minus the prelude is still the student's N, never a prelude line.
std::string after_prelude(const std::string& student, const TokenizedSource& src, int prelude_lines,
                          bool keep_version = false) {
    SourceRewriter edit(student);
    if (!src.tokens.empty() && !keep_version)
        if (const Directive* d = src.directive_of(src.tokens.front()); d && d->name == "version") edit.erase(d->offset, d->end);
    for (const Directive& d : src.directives) {
        if (d.name != "line" || d.end_token < d.first_token + 3) continue;
        const Token& number = src.tokens[d.first_token + 2];
        if (plain_line_number(number)) edit.replace(number, std::to_string(std::stol(std::string(number.spelling)) + prelude_lines));
    }
    return edit.empty() ? student : edit.result();
}

// Only the identifier the compiler sees asks for three.js's output: a comment
// that mentions it does not (a second output would break a shader that
// declares its own).
bool uses_gl_frag_color(const TokenizedSource& src) {
    return std::any_of(src.tokens.begin(), src.tokens.end(),
                       [](const Token& t) { return t.kind == TokenKind::identifier && t.is("gl_FragColor"); });
}

ShaderFile with_prelude(const ShaderFile& student, const std::string& prelude) {
    ShaderFile f = student;
    f.prelude_lines = count_line_ends(prelude);
    f.text = prelude + after_prelude(student.text, tokenize_glsl(student.text), f.prelude_lines);
    return f;
}

// three.js with glslVersion: THREE.GLSL3 on a RawShaderMaterial: "#version
// 300 es\n" + the student's text. A #version of the student's own stays, and
// the compiler rejects it as a second one, as it does in the browser.
ShaderFile with_version_line(const ShaderFile& student) {
    static constexpr std::string_view kVersion = "#version 300 es\n";
    ShaderFile f = student;
    f.prelude_lines = 1;
    f.text = std::string(kVersion) + after_prelude(student.text, tokenize_glsl(student.text), 1, true);
    return f;
}

bool has_version_directive(const TokenizedSource& src) {
    return std::any_of(src.directives.begin(), src.directives.end(), [](const Directive& d) { return d.name == "version"; });
}

// `in`/`out` as a file-scope storage qualifier (not a parameter's), or `layout`.
bool uses_glsl_es_300_syntax(const TokenizedSource& src) {
    int braces = 0, parens = 0;
    for (const Token& t : src.tokens) {
        if (t.directive >= 0) continue;
        if (t.is("{")) ++braces;
        if (t.is("}")) --braces;
        if (t.is("(")) ++parens;
        if (t.is(")")) --parens;
        if (t.kind != TokenKind::identifier) continue;
        if (t.is("layout")) return true;
        if (braces == 0 && parens == 0 && (t.is("in") || t.is("out"))) return true;
    }
    return false;
}

}  // namespace

std::string glsl3_hint(Convention convention, const ShaderFile& student) {
    const TokenizedSource src = tokenize_glsl(student.text);
    if (convention == Convention::three_raw && !has_version_directive(src) && uses_glsl_es_300_syntax(src))
        return fmt::format("no #version line: three.js's RawShaderMaterial compiles this stage as GLSL ES 1.00, "
                           "but it uses GLSL ES 3.00 (in, out, layout): if the material sets glslVersion: THREE.GLSL3, "
                           "check it with --convention three-glsl3 (three.js then writes #version 300 es first); "
                           "otherwise add #version 300 es as its first line");
    if (convention == Convention::three_glsl3 && has_version_directive(src))
        return std::string("this stage has its own #version line, and under glslVersion: THREE.GLSL3 three.js writes "
                           "#version 300 es before it, so the browser rejects it too: remove the line, or check it "
                           "with --convention three-raw");
    return "";
}

std::optional<Convention> parse_convention(std::string_view name) {
    for (Convention c : {Convention::shaderlab, Convention::three, Convention::three_raw, Convention::three_glsl3})
        if (convention_name(c) == name) return c;
    return std::nullopt;
}

std::string_view convention_name(Convention convention) {
    switch (convention) {
        case Convention::shaderlab: return "shaderlab";
        case Convention::three: return "three";
        case Convention::three_raw: return "three-raw";
        case Convention::three_glsl3: return "three-glsl3";
    }
    return "?";
}

ShaderPair apply_convention(Convention convention, const ShaderPair& student) {
    if (convention == Convention::three_glsl3)
        return {with_version_line(student.vertex), with_version_line(student.fragment)};
    if (convention != Convention::three) return student;
    const TokenizedSource fragment = tokenize_glsl(student.fragment.text);
    std::string fragment_prelude(kThreeFragmentHead);
    if (uses_gl_frag_color(fragment)) fragment_prelude += kThreeFragColor;
    fragment_prelude += kThreeFragmentTail;
    ShaderFile f = student.fragment;
    f.prelude_lines = count_line_ends(fragment_prelude);
    f.text = fragment_prelude + after_prelude(student.fragment.text, fragment, f.prelude_lines);
    return {with_prelude(student.vertex, std::string(kThreeVertex)), f};
}

}  // namespace glint
