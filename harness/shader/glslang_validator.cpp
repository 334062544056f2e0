#include "shader/glslang_validator.hpp"

#include <algorithm>
#include <memory>
#include <mutex>

#include <fmt/format.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include "shader/compile_hints.hpp"
#include "shader/glsl_tokens.hpp"

namespace glint {

bool Reflection::uses(const std::string& uniform) const {
    return std::any_of(uniforms.begin(), uniforms.end(), [&](const auto& u) { return u.name == uniform; });
}

namespace {

void ensure_glslang_initialised() {
    static std::once_flag once;
    std::call_once(once, [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
    });
}

EShLanguage language_of(Stage s) { return s == Stage::vertex ? EShLangVertex : EShLangFragment; }

// The line of the first error glslang reports for `text` (0: it compiles), for
// a hint's check: the text as the student's with one edit.
int first_error_line(EShLanguage language, const std::string& text, const GlslVersion& v, EShMessages messages) {
    glslang::TShader shader(language);
    const char* s = text.c_str();
    const int length = static_cast<int>(text.size());
    shader.setStringsWithLengths(&s, &length, 1);
    if (shader.parse(GetDefaultResources(), 100, v.es ? EEsProfile : ECoreProfile, false, false, messages)) return 0;
    for (const auto& d : parse_info_log(shader.getInfoLog(), nullptr, "glslang"))
        if (d.severity == "error" && d.line > 0) return d.line;
    return -1;  // an error with no line: nothing to compare, never a hint
}

}  // namespace

ValidationResult validate_with_glslang(const ShaderPair& shaders) {
    ensure_glslang_initialised();
    ValidationResult result;
    result.version = detect_version(shaders.vertex.text);
    const GlslVersion fragment_version = detect_version(shaders.fragment.text);

    const auto messages = static_cast<EShMessages>(EShMsgDefault | EShMsgCascadingErrors);
    std::unique_ptr<glslang::TShader> compiled[2];
    bool compiled_ok = true;
    for (Stage stage : {Stage::vertex, Stage::fragment}) {
        const ShaderFile& file = shaders[stage];
        // glslang reads past a NUL byte but the driver stops there, and then
        // blames line 1: reject it here, where its line is known.
        if (const size_t nul = file.text.find('\0'); nul != std::string::npos) {
            const int line = LineIndex(file.text).line_of(nul);
            result.diagnostics.push_back({"glslang", file.name, line, "error",
                                          "a NUL byte in the source: GLSL is text, and a driver stops reading there", "", ""});
            compiled_ok = false;
            continue;
        }
        auto shader = std::make_unique<glslang::TShader>(language_of(stage));
        const char* text = file.text.c_str();
        const int length = static_cast<int>(file.text.size());
        const char* name = file.name.c_str();
        shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
        // No client environment: plain GLSL for an OpenGL driver, not GLSL for
        // SPIR-V (which would demand layout(location) on every uniform).
        const GlslVersion v = stage == Stage::vertex ? result.version : fragment_version;
        const bool ok = shader->parse(GetDefaultResources(), 100, v.es ? EEsProfile : ECoreProfile, false, false, messages);
        auto diags = parse_info_log(shader->getInfoLog(), &file, "glslang");
        if (!ok) add_missing_semicolon_hints(diags, file, [&](const std::string& fixed) {
            return first_error_line(language_of(stage), fixed, v, messages);
        });
        result.diagnostics.insert(result.diagnostics.end(), diags.begin(), diags.end());
        if (!ok) {
            compiled_ok = false;
            if (diags.empty() || std::none_of(diags.begin(), diags.end(), [](auto& d) { return d.severity == "error"; }))
                result.diagnostics.push_back({"glslang", file.name, 0, "error", "shader does not compile", "", ""});
        }
        compiled[stage == Stage::vertex ? 0 : 1] = std::move(shader);
    }
    if (!compiled_ok) {
        add_swapped_files_hint(result.diagnostics, shaders);
        return result;
    }

    if (fragment_version.number != result.version.number || fragment_version.es != result.version.es) {
        result.diagnostics.push_back({"glslang", shaders.fragment.name, 0, "error",
                                      fmt::format("fragment shader is GLSL {} but the vertex shader is GLSL {}",
                                                  fragment_version.str(), result.version.str()),
                                      "", ""});
        return result;
    }

    glslang::TProgram program;
    program.addShader(compiled[0].get());
    program.addShader(compiled[1].get());
    if (!program.link(messages)) {
        auto diags = parse_info_log(program.getInfoLog(), nullptr, "glslang link");
        if (diags.empty()) diags.push_back({"glslang link", "", 0, "error", "program does not link", "", ""});
        result.diagnostics.insert(result.diagnostics.end(), diags.begin(), diags.end());
        add_swapped_files_hint(result.diagnostics, shaders);
        return result;
    }
    if (!program.buildReflection(EShReflectionDefault)) {
        result.diagnostics.push_back({"glslang", "", 0, "error", "reflection failed", "", ""});
        return result;
    }
    for (int i = 0; i < program.getNumLiveUniformVariables(); ++i) {
        const auto& u = program.getUniform(i);
        result.reflection.uniforms.push_back({u.name, glsl_type_from_gl_enum(u.glDefineType), u.glDefineType, std::max(1, u.size)});
    }
    for (int i = 0; i < program.getNumLiveAttributes(); ++i) {
        const auto& a = program.getPipeInput(i);
        if (a.name.rfind("gl_", 0) == 0) continue;  // built-ins need no binding
        result.reflection.attributes.push_back({a.name, glsl_type_from_gl_enum(a.glDefineType), a.glDefineType, 1});
    }
    if (const glslang::TIntermediate* v = program.getIntermediate(EShLangVertex),
        *f = program.getIntermediate(EShLangFragment);
        v && f)
        result.facts = analyse_shader_facts(*v, *f, shaders.vertex);
    result.ok = true;
    return result;
}

}  // namespace glint
