#include "shader/convention.hpp"

#include <algorithm>
#include <regex>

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

int count_lines(std::string_view text) { return int(std::count(text.begin(), text.end(), '\n')); }

// three.js writes the #version line itself; a student's own would come after
// the prelude, where it is an error. It becomes an empty line, so every line keeps its number.
std::string without_version_line(std::string text) {
    static const std::regex version_re(R"((^|\n)([ \t]*#[ \t]*version[^\n]*))");
    std::smatch m;
    if (std::regex_search(text, m, version_re)) text.replace(size_t(m.position(2)), size_t(m.length(2)), "");
    return text;
}

bool uses_gl_frag_color(const std::string& text) {
    static const std::regex re(R"(\bgl_FragColor\b)");
    return std::regex_search(text, re);
}

ShaderFile with_prelude(const ShaderFile& student, std::string prelude) {
    ShaderFile f = student;
    f.prelude_lines = count_lines(prelude);
    f.text = prelude + without_version_line(student.text);
    return f;
}

}  // namespace

std::optional<Convention> parse_convention(std::string_view name) {
    for (Convention c : {Convention::shaderlab, Convention::three, Convention::three_raw})
        if (convention_name(c) == name) return c;
    return std::nullopt;
}

std::string_view convention_name(Convention convention) {
    switch (convention) {
        case Convention::shaderlab: return "shaderlab";
        case Convention::three: return "three";
        case Convention::three_raw: return "three-raw";
    }
    return "?";
}

ShaderPair apply_convention(Convention convention, const ShaderPair& student) {
    if (convention != Convention::three) return student;
    std::string fragment_prelude(kThreeFragmentHead);
    if (uses_gl_frag_color(student.fragment.text)) fragment_prelude += kThreeFragColor;
    fragment_prelude += kThreeFragmentTail;
    return {with_prelude(student.vertex, std::string(kThreeVertex)), with_prelude(student.fragment, fragment_prelude)};
}

}  // namespace glint
