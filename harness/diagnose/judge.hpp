#pragma once
// The verdict on one rendered case: does the student's image match the
// reference or one of the task's accepted variants? If not, which known
// mistake — a structural one from the catalogue, or wrong parameters found by
// the fit — explains it much better than every accepted variant?
#include <optional>
#include <string>
#include <vector>

#include "compare/image_compare.hpp"
#include "compare/student_image.hpp"
#include "case/tolerance.hpp"
#include "diagnose/parameter_fit.hpp"
#include "reference/reference_renderer.hpp"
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
    std::optional<ParameterFit> fit;       // failed cases only
    double reference_ms = 0.0;      // rasterising and shading the accepted formulations
    double compare_ms = 0.0;        // comparing against them
    double diagnose_ms = 0.0;       // the mistake catalogue and the fit
};

struct JudgeOptions {
    bool diagnose = true;         // the mistake catalogue and the fit, on a failing image
    bool estimate_spread = false; // the reference's fp32 spread at every pixel (glint stability), not only where needed
};

Judgement judge(const Scene& scene, const StudentImage& student, const Tolerance& tolerance,
                const JudgeOptions& options = {});

// A mistake explaining an image by its failing pixels needs at least this many
// failing against the closest accepted formulation: fewer are noise.
inline constexpr size_t kExplainMinFailingPixels = 20;

// A mistake explains an image when the student's image is close to it in
// absolute terms and measurably closer than to any accepted variant.
bool explains(const MistakeMatch& m, const CompareMetrics& closest_variant);

}  // namespace glint
