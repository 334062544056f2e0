#include "run/case_runner.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "compare/student_image.hpp"
#include "diagnose/judge.hpp"
#include "case/case_scene.hpp"
#include "reference/rasteriser.hpp"
#include "reference/reference_renderer.hpp"
#include "run/reference_images.hpp"
#include "scene/param_overrides.hpp"
#include "util/error.hpp"
#include "util/parallel.hpp"
#include "util/stopwatch.hpp"

namespace glint {


Scene build_scene_for(const ShaderUnderTest& shader, const CaseFile& c, const std::filesystem::path& mesh_dir) {
    Scene scene = build_scene(c, mesh_dir);
    if (shader.binding.headlight()) move_light_to_camera(scene);
    return scene;
}

namespace {

// Pixels the reference certainly covers (away from the far plane, where the
// 24-bit depth rounding of GL and the reference may differ) that no fragment reached.
size_t undrawn_pixels(const RasterResult& raster, const Image<uint8_t>& drawn) {
    if (drawn.width != raster.width || drawn.height != raster.height) return 0;
    size_t n = 0;
    for_each_full_pixel(raster, [&](int, int, size_t p, uint32_t c) {
        if (!drawn.pixels[p] && raster.candidates[c].depth < 0.9999) ++n;
    });
    return n;
}

// The raw image's anomalies, `risky` ones (NaN, Inf, alpha != 1: the canvas
// shows them in ways the student did not mean) or the others (a channel above 1
// or below 0, which the canvas clamps: a correct Phong shader's highlight
// goes above 1 wherever ka + kd + ks does).
std::string raw_text(const RawAnomalies& a, bool risky) {
    std::string w;
    const auto add = [&](size_t n, const char* what) {
        if (n) w += fmt::format("{}{} px {}", w.empty() ? "" : ", ", n, what);
    };
    if (risky) {
        add(a.nan, "NaN");
        add(a.inf, "Inf");
        add(a.alpha_not_one, "with alpha != 1");
    } else {
        add(a.negative, "with a negative channel");
        add(a.above_one, "with a channel above 1");
    }
    return w.empty() ? w : "raw fragColor: " + w + (risky ? "" : " (the canvas clamps it to 0..1)");
}

}  // namespace

std::optional<SixteenBitRun> run_case_at_16_bits(const ShaderUnderTest& shader, const CaseFile& c, GlRenderer& renderer,
                                                 const RunOptions& options) {
    if (!shader.as_written || !supports(light_support(shader.binding), c.scene.light.type)) return std::nullopt;
    if (c.mesh.needs_mesh_dir() && options.mesh_dir.empty()) return std::nullopt;
    try {
        const Scene scene = build_scene_for(shader, c, options.mesh_dir);
        const std::vector<UniformValue> uniforms = evaluate_uniforms(shader.binding, scene);
        GlRenderer::Output r =
            renderer.render(*shader.as_written, shader.binding, uniforms, scene.mesh, scene.width, scene.height);
        const StudentImage student = student_image(std::move(r.raw), r.model_pass);
        const Judgement j = judge(scene, student, c.tolerance, JudgeOptions{false, false});
        return SixteenBitRun{j.passed, j.result.metrics.max_error, j.result.metrics.failing};
    } catch (const std::exception&) {
        return std::nullopt;  // the verdict's own run reports what went wrong
    }
}

// One render with the flags; two more, with the undefined results replaced, only where a flag is set.
static void render_sanitizer_renders(const ShaderUnderTest& shader, const std::vector<UniformValue>& uniforms,
                                     RenderedCase& rc, GlRenderer& renderer) {
    const Scene& scene = *rc.scene;
    GlRenderer::SanitizerFlags f =
        renderer.render_sanitizer(*shader.sanitized, shader.binding, uniforms, scene.mesh, scene.width, scene.height);
    const auto any = [](const Image<uint32_t>& i) {
        return std::any_of(i.pixels.begin(), i.pixels.end(), [](uint32_t v) { return v != 0; });
    };
    rc.instrumented = &shader.sanitizer;
    if (any(f.fragment) || any(f.vertex)) {
        for (int resolve : {1, 2}) {
            std::vector<UniformValue> u = uniforms;
            u.push_back({"glint_resolve", Value{GlslType::int_, {double(resolve)}}});
            FloatImage raw =
                renderer.render(*shader.sanitized, shader.binding, u, scene.mesh, scene.width, scene.height).raw;
            (resolve == 1 ? rc.sanitizer.resolved_zero : rc.sanitizer.resolved_one) = std::move(raw);
        }
    }
    rc.sanitizer.fragment_flags = std::move(f.fragment);
    rc.sanitizer.vertex_flags = std::move(f.vertex);
}

void add_sanitizer_renders(const ShaderUnderTest& shader, RenderedCase& rc, GlRenderer& renderer) {
    if (!rc.scene || !shader.sanitized || rc.instrumented) return;
    try {
        render_sanitizer_renders(shader, evaluate_uniforms(shader.binding, *rc.scene), rc, renderer);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        rc.scene.reset();  // as render_case does when a render throws
        rc.outcome.verdict = Verdict::error;
        rc.outcome.reason = e.what();
    }
}

RenderedCase render_case(const ShaderUnderTest& shader, const CaseFile& c, GlRenderer& renderer,
                         const RunOptions& options) {
    RenderedCase rc;
    CaseOutcome& out = rc.outcome;
    out.name = c.name;
    out.description = c.description;
    out.task = c.task;
    out.tolerance = c.tolerance;
    out.times.glslang_ms = shader.glslang_ms;
    out.times.driver_ms = shader.driver_ms;

    const LightSupport light = light_support(shader.binding);
    if (!supports(light, c.scene.light.type)) {
        out.verdict = Verdict::not_applicable;
        out.reason = fmt::format("{} light case; the shader takes only a {} light",
                                 c.scene.light.type == LightType::point ? "point" : "directional",
                                 light == LightSupport::point ? "point" : "directional");
        if (std::string w = inactive_light_warning(shader.binding, c.scene.light.type); !w.empty())
            out.warnings.push_back(std::move(w));
        return rc;
    }
    if (light == LightSupport::hard_coded)
        out.warnings.push_back("the shader binds neither Light Position nor Light Direction: its light is hard-coded");

    if (c.mesh.needs_mesh_dir() && options.mesh_dir.empty()) {
        out.verdict = Verdict::not_applicable;
        out.reason = fmt::format("needs the OBJ mesh {}: say where it is with --meshes DIR", c.mesh.file);
        return rc;
    }
    try {
        rc.scene = build_scene_for(shader, c, options.mesh_dir);
        const Scene& scene = *rc.scene;
        const std::vector<UniformValue> uniforms = evaluate_uniforms(shader.binding, scene, &out.warnings);

        // --repeat N: the render's time is the median of N renders (the first
        // one's image is judged; llvmpipe renders the same image every time).
        std::vector<double> render_times;
        GlRenderer::Output& rendered = rc.rendered;
        for (int i = 0; i < std::max(1, options.repeat); ++i) {
            Stopwatch render_time;
            GlRenderer::Output r = renderer.render(*shader.program, shader.binding, uniforms, scene.mesh, scene.width, scene.height);
            render_times.push_back(render_time.ms());
            if (i == 0) rendered = std::move(r);
        }
        std::nth_element(render_times.begin(), render_times.begin() + long(render_times.size() / 2), render_times.end());
        out.times.render_ms = render_times[render_times.size() / 2];
        if (shader.sanitized) render_sanitizer_renders(shader, uniforms, rc, renderer);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        rc.scene.reset();
        out.verdict = Verdict::error;
        out.reason = e.what();
    }
    return rc;
}

// What the judgement says of the case, as the outcome records it (its figures
// come later, against the reference the judgement names).
static void take_judgement(CaseOutcome& out, const Judgement& j) {
    out.times.reference_ms = j.reference_ms;
    out.times.compare_ms = j.compare_ms;
    out.times.diagnose_ms = j.diagnose_ms;
    out.variant = j.variant;
    out.closest_variant_rmse = j.closest_variant.rmse;
    out.closest_variant_failing_fraction = j.closest_variant.failing_fraction;
    out.explaining = j.explaining;
    out.unpredicting = j.unpredicting;
    out.fit = j.fit;
    out.verdict = j.passed ? Verdict::passed : Verdict::failed;
}

CaseOutcome judge_case(RenderedCase&& rc, const CaseFile& c, const RunOptions& options, JudgeMemo* memo) {
    CaseOutcome out = std::move(rc.outcome);
    if (!rc.scene) return out;
    try {
        const Scene& scene = *rc.scene;
        GlRenderer::Output& rendered = rc.rendered;
        const StudentImage student = student_image(std::move(rendered.raw), rendered.model_pass);

        out.raw = scan_raw(student.raw);
        const ParallelScope reference_threads(unsigned(options.reference_threads));
        Judgement j = judge(scene, student, c.tolerance, {options.diagnose, options.estimate_spread}, memo);
        take_judgement(out, j);
        const ReferenceImage& ref = j.reference;
        CompareResult& cmp = j.result;

        // A case must show its object; and a shader must draw it where it certainly
        // covers the screen, or a black-on-black case passes a shader that discards everything.
        if (std::none_of(ref.raster->coverage.pixels.begin(), ref.raster->coverage.pixels.end(),
                         [](Coverage v) { return v != Coverage::none; }))
            throw InputError(fmt::format("{}: the object covers no pixel on screen: not a valid case "
                                         "(is the camera looking away from it, or is it clipped?)", c.path.string()));
        const size_t undrawn = undrawn_pixels(*ref.raster, rendered.drawn);

        out.metrics = cmp.metrics;
        if (undrawn > size_t(c.tolerance.max_failing_pixels)) {
            const std::string why = fmt::format("the object is not drawn at {} px it certainly covers (does the shader "
                                                "discard, or put gl_Position where nothing is drawn?)", undrawn);
            if (out.verdict == Verdict::passed) out.reason = why;
            else out.warnings.push_back(why);
            out.verdict = Verdict::failed;
        }
        if (std::string w = raw_text(out.raw, true); !w.empty()) out.warnings.push_back(std::move(w));
        if (std::string w = raw_text(out.raw, false); !w.empty()) out.notes.push_back(std::move(w));
        if (rc.instrumented) {
            out.sanitizer = sanitizer_findings(*rc.instrumented, rc.sanitizer, cmp.status, c.tolerance.lsb);
            // An undefined operation of the student's own that decides judged pixels the reference
            // defines fails the case: llvmpipe's value there is one implementation's choice.
            for (const auto& f : out.sanitizer) {
                if (f.decided <= size_t(std::max<long>(0, c.tolerance.max_failing_pixels))) continue;
                if (out.verdict == Verdict::passed) {
                    out.verdict = Verdict::failed;
                    out.reason = sanitizer_verdict_text(f);
                } else {
                    out.warnings.push_back(sanitizer_verdict_text(f));
                }
            }
        }
        // The reference's own undefined or ill-conditioned pixels are the case's
        // matter, not the student's: a note.
        if (cmp.metrics.undefined)
            out.notes.push_back(fmt::format("{} px left without a verdict: the reference meets {} (undefined in GLSL)",
                                               cmp.metrics.undefined, undefined_ops_text(cmp.metrics.undefined_ops)));
        if (cmp.metrics.ill_conditioned)
            out.notes.push_back(fmt::format("{} px left without a verdict: ill-conditioned (a correct fp32 evaluation "
                                               "may land more than half the range away)", cmp.metrics.ill_conditioned));
        if (!options.references_dir.empty()) {
            out.reference_drift = reference_drift(exact_image(ref), options.references_dir, c.name);
            if (*out.reference_drift > 0) {
                out.verdict = Verdict::failed;
                out.reason = fmt::format("the CPU reference no longer reproduces references/{}.png at {} px "
                                         "(run glint bless if the change is intended)", c.name, *out.reference_drift);
            }
        }
        if (options.keep_images) {
            out.shown = student.shown;
            out.reference = exact_image(ref);
            out.error_map = std::move(cmp.error_map);
            out.coverage = ref.raster->coverage;
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        out.verdict = Verdict::error;
        out.reason = e.what();
    }
    return out;
}

CaseOutcome run_case(const ShaderUnderTest& shader, const CaseFile& c, GlRenderer& renderer, const RunOptions& options,
                     JudgeMemo* memo) {
    return judge_case(render_case(shader, c, renderer, options), c, options, memo);
}

}  // namespace glint
