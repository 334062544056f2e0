#include "run/shader_under_test.hpp"

#include "shader/declared_uniforms.hpp"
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

namespace {

ShaderPair promoted(const ShaderPair& p) {
    ShaderPair out = p;
    out.vertex.text = promote_precision(p.vertex.text);
    out.fragment.text = promote_precision(p.fragment.text);
    return out;
}

}  // namespace

std::unique_ptr<ShaderUnderTest> prepare_shader(ShaderPair sources, const BindOverrides& overrides,
                                                const ShaderOptions& options) {
    auto s = std::make_unique<ShaderUnderTest>();
    s->sources = std::move(sources);
    s->compiled = apply_convention(options.convention, s->sources);
    Stopwatch glslang_time;
    s->validation = validate_with_glslang(s->compiled);
    s->glslang_ms = glslang_time.ms();

    // The driver compiles even when glslang rejects: its log is reported too,
    // and the two disagree sometimes.
    GlContext& context = GlContext::acquire(api_for(s->validation.version));
    s->gl = context.info();
    s->asks_reduced_precision = asks_for_reduced_precision(s->sources.vertex.text) ||
                                asks_for_reduced_precision(s->sources.fragment.text);
    const bool promote = options.precision == PrecisionMode::browser && s->asks_reduced_precision;
    Stopwatch driver_time;
    s->program = std::make_unique<GlProgram>(promote ? promoted(s->compiled) : s->compiled);
    s->driver_ms = driver_time.ms();
    s->driver_diagnostics = s->program->diagnostics();
    // The driver saw the promoted text: quote the student's own lines.
    if (promote) quote_student_lines(s->driver_diagnostics, s->compiled);
    if (s->rejected()) {
        // The compilers' words never mention the version line three.js writes (or does not).
        for (const ShaderFile* f : {&s->sources.vertex, &s->sources.fragment})
            if (std::string hint = glsl3_hint(options.convention, *f); !hint.empty())
                s->validation.diagnostics.insert(s->validation.diagnostics.begin(),
                                                 Diagnostic{"glint", f->name, 0, "error", std::move(hint), "", ""});
        return s;
    }
    if (promote) {
        s->as_written = std::make_unique<GlProgram>(s->compiled);
        if (!s->as_written->ok()) {
            for (const auto& d : s->as_written->diagnostics())
                if (d.severity == "error" && s->rejected_as_written.empty()) s->rejected_as_written = d.format();
            if (s->rejected_as_written.empty()) s->rejected_as_written = "it does not compile or link";
            s->as_written.reset();
        }
    }
    std::vector<std::string> declared = declared_uniform_names(s->compiled.vertex.text);
    for (std::string& n : declared_uniform_names(s->compiled.fragment.text)) declared.push_back(std::move(n));
    s->binding = resolve_binding(s->validation.reflection, overrides, options.convention, declared);
    return s;
}

}  // namespace glint
