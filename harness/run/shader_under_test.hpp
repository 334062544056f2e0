#pragma once
// A shader pair made ready once, for all the cases it runs: the convention's
// prelude; glslang's compile, link and reflection of the student's text; the
// driver's compile and link of the text a desktop browser would run (mediump
// and lowp promoted, unless --precision as-written; locals and outputs nobody
// initialised start at zero, unless --zero-init as-written); the binding of its inputs.
#include <memory>
#include <string>
#include <vector>

#include "gl/egl_context.hpp"
#include "gl/gl_program.hpp"
#include "scene/binding.hpp"
#include "shader/convention.hpp"
#include "shader/glslang_validator.hpp"
#include "shader/precision.hpp"
#include "shader/sanitizer.hpp"
#include "shader/zero_init.hpp"

namespace glint {

struct ShaderOptions {
    Convention convention = Convention::shaderlab;
    PrecisionMode precision = PrecisionMode::browser;
    ZeroInitMode zero_init = ZeroInitMode::browser;
    bool sanitizer = true;  // the instrumented second render (shader/sanitizer.hpp)
    // The pair as written beside the promoted one, for the 16-bit note: the
    // repair search, which never gives that note, goes without its compile.
    bool as_written = true;
};

struct ShaderUnderTest {
    ShaderPair sources;   // as the student wrote them
    ShaderPair compiled;  // with the convention's prelude: what glslang sees
    ValidationResult validation;
    std::unique_ptr<GlProgram> program;  // what the verdict is on
    std::vector<Diagnostic> driver_diagnostics;
    // A pair that asks for mediump or lowp, checked with them promoted: the
    // same pair as written, which llvmpipe runs at 16 bits (null when it does not apply).
    bool asks_reduced_precision = false;
    std::unique_ptr<GlProgram> as_written;
    std::string rejected_as_written;  // the driver's first error, when only the as-written pair fails
    // The variables the shader certainly reads before writing (shader/zero_init.hpp), one line each.
    std::vector<std::string> zero_init_warnings;
    // The sanitizer: the driver's text instrumented, and its program (null where
    // the pair cannot be instrumented or the instrumented pair does not link).
    InstrumentedPair sanitizer;
    std::unique_ptr<GlProgram> sanitized;
    Binding binding;
    GlInfo gl;
    double glslang_ms = 0.0;
    double driver_ms = 0.0;

    bool rejected() const { return !validation.ok || !program || !program->ok(); }
    std::vector<Diagnostic> errors() const;   // every error, glslang's first
};

// Validates and compiles; binds only when both compilers accept the pair.
// Throws InputError when an active input cannot be bound.
std::unique_ptr<ShaderUnderTest> prepare_shader(ShaderPair sources, const BindOverrides& overrides,
                                                const ShaderOptions& options = {});

// The sanitizer's instrumented program for a shader prepared without it
// (options.sanitizer false), as prepare_shader with it on would have made it:
// the repair search compiles it only for a candidate that passes a case, since
// the sanitizer can fail a passing case but never changes a failing one.
// Does nothing for a rejected shader or one that has it already.
void attach_sanitizer(ShaderUnderTest& shader, const ShaderOptions& options);

}  // namespace glint
