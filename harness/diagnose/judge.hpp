#pragma once
// The verdict on one rendered case: does the student's image match the
// reference or one of the task's accepted variants? If not, which known
// mistake — a structural one from the catalogue, or wrong parameters found by
// the fit — explains it much better than every accepted variant?
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compare/image_compare.hpp"
#include "compare/student_image.hpp"
#include "case/tolerance.hpp"
#include "diagnose/parameter_fit.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/shading_samples.hpp"
#include "scene/scene.hpp"

namespace glint {

struct MistakeMatch {
    std::string name;
    std::string description;          // the formulation's words (reference/formulation.hpp)
    double rmse = 0.0;              // LSB, student vs this mistake
    double failing_fraction = 0.0;  // at the case's tolerance
    std::string advice;
    std::vector<RepairEdit> undone_by;
};

struct Judgement {
    bool passed = false;
    // Passed: the formulation matched, with `result` against it. Failed: the
    // closest accepted formulation's name, while `result` (figures and error
    // map) is against the reference itself: the student's distance from the
    // handout, not from a variant chosen for being close.
    std::string variant;
    CompareResult result;
    ReferenceImage reference;       // the image `result` is against
    CompareMetrics closest_variant; // failed: the closest accepted formulation's own figures
    std::vector<MistakeMatch> explaining;  // mistakes that explain the image, best first (failed cases only)
    // Mistakes that predict too little of this image to be held to it (fp32
    // rounding decides the rest: reference/undefined_ops.hpp): no evidence either way.
    std::vector<std::string> unpredicting;
    std::optional<ParameterFit> fit;       // failed cases only
    double reference_ms = 0.0;      // rasterising and shading the accepted formulations
    double compare_ms = 0.0;        // comparing against them
    double diagnose_ms = 0.0;       // the mistake catalogue and the fit
};

struct JudgeOptions {
    bool diagnose = true;         // the mistake catalogue and the fit, on a failing image
    bool estimate_spread = false; // the reference's fp32 spread at every pixel (glint stability), not only where needed
};

// What judging one case has computed of the CPU reference: the rasterisation,
// each accepted formulation shaded in full (as judging first needed it), and
// each one's fp32 spread at the candidates it was estimated at. A memo makes
// judging another image of the same scene (the repair search's candidates,
// harness/repair/) run the same steps, with the same tolerance and the same
// accepted variants, without evaluating anything twice: what one image needed
// is looked up for the next, and only what none before needed is computed.
// Values are per candidate and do not depend on the image, so a memoised
// judgement is bit for bit the one a fresh judge() gives. Not thread-safe: one
// memo per case, used by one thread at a time.
struct JudgeMemo {
    std::shared_ptr<const RasterResult> raster;
    std::vector<Formulation> accepted;
    std::vector<std::optional<ReferenceImage>> refs;  // parallel to accepted
    std::vector<Conditioning> spreads;                // parallel to accepted; valid where `estimated`
    std::vector<std::vector<uint8_t>> estimated;      // per candidate
    std::unique_ptr<VertexCache<double>> vertices = std::make_unique<VertexCache<double>>();
};

// `memo`: reuse and extend what earlier judgements of the same scene computed.
Judgement judge(const Scene& scene, const StudentImage& student, const Tolerance& tolerance,
                const JudgeOptions& options = {}, JudgeMemo* memo = nullptr);

// A mistake explaining an image by its failing pixels needs at least this many
// failing against the closest accepted formulation: fewer are noise.
inline constexpr size_t kExplainMinFailingPixels = 20;

// A mistake explains an image when the student's image is close to it in
// absolute terms and measurably closer than to any accepted variant.
bool explains(const MistakeMatch& m, const CompareMetrics& closest_variant);

}  // namespace glint
