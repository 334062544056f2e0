#include "run/shader_under_test.hpp"

#include "util/stopwatch.hpp"

namespace glint {

std::vector<Diagnostic> ShaderUnderTest::errors() const {
    std::vector<Diagnostic> out;
    for (const auto& d : validation.diagnostics)
        if (d.severity == "error") out.push_back(d);
    for (const auto& d : driver_diagnostics)
        if (d.severity == "error") out.push_back(d);
    return out;
}

std::unique_ptr<ShaderUnderTest> prepare_shader(ShaderPair sources, const BindOverrides& overrides) {
    auto s = std::make_unique<ShaderUnderTest>();
    s->sources = std::move(sources);
    Stopwatch glslang_time;
    s->validation = validate_with_glslang(s->sources);
    s->glslang_ms = glslang_time.ms();

    // The driver compiles even when glslang rejects: its log is reported too,
    // and the two disagree sometimes.
    GlContext& context = GlContext::acquire(api_for(s->validation.version));
    s->gl = context.info();
    Stopwatch driver_time;
    s->program = std::make_unique<GlProgram>(s->sources);
    s->driver_ms = driver_time.ms();
    s->driver_diagnostics = s->program->diagnostics();
    if (!s->rejected()) s->binding = resolve_binding(s->validation.reflection, overrides);
    return s;
}

}  // namespace glint
