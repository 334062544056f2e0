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

// The text the driver gets: each rewrite keeps every line on its number.
ShaderPair for_driver(const ShaderPair& p, bool promote, bool zero_init) {
    ShaderPair out = p;
    if (promote) {
        out.vertex.text = promote_precision(out.vertex.text);
        out.fragment.text = promote_precision(out.fragment.text);
    }
    if (zero_init) {
        out.vertex.text = zero_initialise(out.vertex.text, Stage::vertex);
        out.fragment.text = zero_initialise(out.fragment.text, Stage::fragment);
    }
    return out;
}

bool promotes(const ShaderUnderTest& s, const ShaderOptions& options) {
    return options.precision == PrecisionMode::browser && s.asks_reduced_precision;
}

// `driven`: the text the plain program was compiled from.
void instrument(ShaderUnderTest& s, const ShaderPair& driven) {
    s.sanitizer = instrument_for_sanitizer(driven);
    if (s.sanitizer.ok) {
        s.sanitized = std::make_unique<GlProgram>(s.sanitizer.pair);
        if (!s.sanitized->ok()) s.sanitized.reset();  // the verdict stands on the plain program alone
    }
}

}  // namespace

void attach_sanitizer(ShaderUnderTest& s, const ShaderOptions& options) {
    if (s.rejected() || s.sanitized || s.sanitizer.ok) return;
    instrument(s, for_driver(s.compiled, promotes(s, options), options.zero_init == ZeroInitMode::browser));
}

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
    const bool promote = promotes(*s, options);
    const bool zero_init = options.zero_init == ZeroInitMode::browser;
    Stopwatch driver_time;
    const ShaderPair driven = for_driver(s->compiled, promote, zero_init);
    s->program = std::make_unique<GlProgram>(driven);
    s->driver_ms = driver_time.ms();
    s->driver_diagnostics = s->program->diagnostics();
    // The driver saw a rewritten text: quote the student's own lines.
    if (promote || zero_init) quote_student_lines(s->driver_diagnostics, s->compiled);
    if (s->rejected()) {
        // The compilers' words never mention the version line three.js writes (or does not).
        for (const ShaderFile* f : {&s->sources.vertex, &s->sources.fragment})
            if (std::string hint = glsl3_hint(options.convention, *f); !hint.empty())
                s->validation.diagnostics.insert(s->validation.diagnostics.begin(),
                                                 Diagnostic{"glint", f->name, 0, "error", std::move(hint), "", ""});
        return s;
    }
    for (Stage stage : {Stage::vertex, Stage::fragment})
        for (auto& w : zero_init_warnings(s->compiled[stage], stage)) s->zero_init_warnings.push_back(std::move(w));
    if (promote && options.as_written) {
        // As written for precision only: the 16-bit note is about precision, zeros as browsers give them.
        s->as_written = std::make_unique<GlProgram>(for_driver(s->compiled, false, zero_init));
        if (!s->as_written->ok()) {
            for (const auto& d : s->as_written->diagnostics())
                if (d.severity == "error" && s->rejected_as_written.empty()) s->rejected_as_written = d.format();
            if (s->rejected_as_written.empty()) s->rejected_as_written = "it does not compile or link";
            s->as_written.reset();
        }
    }
    if (options.sanitizer) instrument(*s, driven);
    std::vector<std::string> declared = declared_uniform_names(s->compiled.vertex.text);
    for (std::string& n : declared_uniform_names(s->compiled.fragment.text)) declared.push_back(std::move(n));
    s->binding = resolve_binding(s->validation.reflection, overrides, options.convention, declared);
    return s;
}

}  // namespace glint
