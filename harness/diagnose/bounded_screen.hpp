#pragma once
// Screening the mistake catalogue on a case's sample of pixels, stopping each
// mistake as soon as the sample has decided it. judge() gives a mistake a full
// look when, on the whole sample, it has at most half the closest accepted
// formulation's RMSE or half its failing fraction. Failing pixels and squared
// errors add up pixel by pixel, so part of the sample bounds both from below
// (the RMSE divides by the judged pixels, at most the sample's): once a
// mistake is past both bars, no other pixel can bring it back. Most of the
// catalogue is far off and is ruled out on a third of the sample or less (at
// phong's failing check that was most of the diagnosis). A mistake that is not
// ruled out has been compared on every pixel, so its figures decide it too;
// only one whose RMSE lands within rounding of the bar is left to the plain
// screen. The promising mistakes are therefore exactly the plain screen's.
#include <cstdint>
#include <span>
#include <vector>

#include "case/tolerance.hpp"
#include "compare/image_compare.hpp"
#include "compare/student_image.hpp"
#include "reference/formulation.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/scene.hpp"

namespace glint {

enum class ScreenVerdict { ruled_out, worth_a_full_look, undecided };

// A first, loose look on the sample: only mistakes that come close there are
// shaded in full and held to explains(). The bars are half the closest
// accepted formulation's figures on the sample; passing either is enough.
struct ScreenBars {
    double failing_fraction = 0.0;
    double rmse = 0.0;
    static ScreenBars half_of(const CompareMetrics& closest) {
        return {0.5 * closest.failing_fraction, 0.5 * closest.rmse};
    }
    bool passed_by(const CompareMetrics& m) const { return m.rmse <= rmse || m.failing_fraction <= failing_fraction; }
};

// What a screened formulation's image is judged with: the reference's own
// undefined operations, and the case's fp32 spread (null: none).
struct ScreenContext {
    const Scene& scene;
    const RasterResult& raster;
    const StudentImage& student;
    const Tolerance& tolerance;
    const Conditioning* spread;
    const std::vector<uint8_t>& reference_undefined;
    VertexCache<double>& cache;
};

// `pixels`: the sample (indices y * width + x), `failing` first: the pixels
// the closest accepted formulation fails, where a wrong mistake fails too.
// `failing` is a subsequence of `pixels`.
std::vector<ScreenVerdict> bounded_screen(const ScreenContext& context, std::span<const Formulation> mistakes,
                                          const std::vector<uint32_t>& pixels, const std::vector<uint32_t>& failing,
                                          const ScreenBars& bars);

// A mistake's image is judged where the reference's is: the reference decides
// where GLSL leaves a result undefined. The mistake keeps only its own
// kRoundingDecides, where fp32 rounding, not the shader's formula, decides
// its value (reference/undefined_ops.hpp): there it predicts nothing.
void take_reference_undefined(ReferenceImage& shaded, const std::vector<uint8_t>& reference_undefined);

}  // namespace glint
