#pragma once
// A shader pair made ready once, for all the cases it runs: glslang's compile,
// link and reflection; the driver's compile and link; the binding of its inputs.
#include <memory>
#include <string>
#include <vector>

#include "gl/egl_context.hpp"
#include "gl/gl_program.hpp"
#include "scene/binding.hpp"
#include "shader/glslang_validator.hpp"

namespace glint {

struct ShaderUnderTest {
    ShaderPair sources;
    ValidationResult validation;
    std::unique_ptr<GlProgram> program;
    std::vector<Diagnostic> driver_diagnostics;
    Binding binding;
    GlInfo gl;
    double glslang_ms = 0.0;
    double driver_ms = 0.0;

    bool rejected() const { return !validation.ok || !program || !program->ok(); }
    std::vector<Diagnostic> errors() const;   // every error, glslang's first
};

// Validates and compiles; binds only when both compilers accept the pair.
// Throws InputError when an active input cannot be bound.
std::unique_ptr<ShaderUnderTest> prepare_shader(ShaderPair sources, const BindOverrides& overrides);

}  // namespace glint
