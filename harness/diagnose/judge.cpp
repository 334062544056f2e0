#include "diagnose/judge.hpp"

#include <algorithm>

#include "util/stopwatch.hpp"

namespace glint {

namespace {

// A wrong diagnosis is worse than none, so the bars are high. The mistake's
// image must be at least four times closer to the student's than the closest
// accepted variant, measured either way: by RMSE (when the mistake is also
// within a few LSB in absolute terms), or by the fraction of pixels beyond
// tolerance (when nearly all pixels match the mistake). The second form
// catches small errors whose RMSE drowns in the 0.29 LSB quantisation noise.
constexpr double kExplainRmseLsb = 3.0;
constexpr double kExplainFailingFraction = 0.02;
constexpr double kExplainRatio = 0.25;

}  // namespace

bool explains(const MistakeMatch& m, const CompareMetrics& closest) {
    const bool by_rmse = m.rmse <= kExplainRmseLsb && m.rmse <= kExplainRatio * closest.rmse;
    const bool by_pixels = m.failing_fraction <= kExplainFailingFraction &&
                           m.failing_fraction <= kExplainRatio * closest.failing_fraction;
    return by_rmse || by_pixels;
}

Judgement judge(const Scene& scene, const FloatImage& raw, const Rgba8Image& shown, const Tolerance& tolerance,
                bool diagnose) {
    Judgement j;
    Stopwatch raster_time;
    const auto raster = rasterise_scene(scene, tolerance.coverage_margin);
    j.reference_ms += raster_time.ms();
    bool have_closest = false;
    // One conditioning estimate, from the reference formulation, widens the
    // tolerance for every formulation: the variants and mistakes differ from
    // it in what they compute, not in how well fp32 can compute it.
    // Likewise the reference decides where GLSL leaves the result undefined: a
    // variant or a mistake that meets an undefined operation where the reference
    // does not must not excuse those pixels.
    Conditioning conditioning;
    std::vector<uint8_t> undefined;
    for (const Formulation& f : accepted_formulations(scene.task)) {
        Stopwatch shade_time;
        ReferenceImage ref = shade_reference(scene, raster, f);
        if (conditioning.spread.empty()) {
            conditioning = estimate_conditioning(scene, ref, f);
            undefined = ref.candidate_undefined;
        }
        ref.candidate_undefined = undefined;
        j.reference_ms += shade_time.ms();
        Stopwatch compare_time;
        CompareResult cmp = compare_images(raw, shown, ref, tolerance, &conditioning);
        j.compare_ms += compare_time.ms();
        const bool better = !have_closest || cmp.metrics.failing < j.result.metrics.failing ||
                            (cmp.metrics.failing == j.result.metrics.failing && cmp.metrics.rmse < j.result.metrics.rmse);
        if (cmp.metrics.passed || better) {
            j.variant = f.name;
            j.result = std::move(cmp);
            j.reference = std::move(ref);
            have_closest = true;
        }
        if (j.result.metrics.passed) {
            j.passed = true;
            return j;
        }
    }
    j.closest_variant_rmse = j.result.metrics.rmse;
    if (!diagnose) return j;
    Stopwatch diagnose_time;
    for (const Formulation& m : mistake_catalogue(scene.task)) {
        ReferenceImage ref = shade_reference(scene, raster, m);
        ref.candidate_undefined = undefined;
        // A mistake such as pow of a negative base predicts NaN: there the student's NaN is a match.
        const CompareResult cmp = compare_images(raw, shown, ref, tolerance, &conditioning, NanOutput::matches_nan);
        MistakeMatch match{m.name, m.description, cmp.metrics.rmse, cmp.metrics.failing_fraction};
        if (explains(match, j.result.metrics)) j.explaining.push_back(match);
    }
    std::sort(j.explaining.begin(), j.explaining.end(), [](const auto& a, const auto& b) { return a.rmse < b.rmse; });
    j.diagnose_ms = diagnose_time.ms();
    return j;
}

}  // namespace glint
