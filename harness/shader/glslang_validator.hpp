#pragma once
// Front-end validation with the glslang library: each stage is compiled for its
// own #version, the pair is linked, and the linked program is reflected so the
// binder knows exactly which uniforms and attributes are active.
#include <string>
#include <vector>

#include "shader/glsl_value.hpp"
#include "shader/shader_facts.hpp"
#include "shader/shader_source.hpp"

namespace glint {

struct ReflectedVariable {
    std::string name;     // as GL names it: "light.position", "weights[0]"
    GlslType type = GlslType::unknown;
    int gl_type = 0;      // GL enum, for messages about types glint does not know
    int array_size = 1;
};

struct Reflection {
    std::vector<ReflectedVariable> uniforms;
    std::vector<ReflectedVariable> attributes;  // active vertex inputs
    bool uses(const std::string& uniform) const;
};

struct ValidationResult {
    bool ok = false;
    GlslVersion version;
    std::vector<Diagnostic> diagnostics;  // errors and warnings, in the user's file names
    Reflection reflection;                // filled when ok
    ShaderFacts facts;                    // from the linked AST, when ok (facts.analysed says whether it ran)
};

ValidationResult validate_with_glslang(const ShaderPair& shaders);

}  // namespace glint
