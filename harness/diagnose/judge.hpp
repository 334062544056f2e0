#pragma once
// The verdict on one rendered case: does the student's image match the
// reference or one of the task's accepted variants? If not, which known
// mistake explains it much better than every accepted variant?
#include <string>
#include <vector>

#include "compare/image_compare.hpp"
#include "compare/tolerance.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/scene.hpp"

namespace glint {

struct MistakeMatch {
    std::string name;
    std::string description;
    double rmse = 0.0;              // LSB, student vs this mistake
    double failing_fraction = 0.0;  // at the case's tolerance
};

struct Judgement {
    bool passed = false;
    std::string variant;            // the formulation the metrics are against (the matched one, or the closest)
    CompareResult result;
    ReferenceImage reference;       // that formulation's image
    double closest_variant_rmse = 0.0;
    std::vector<MistakeMatch> explaining;  // mistakes that explain the image, best first (failed cases only)
    double reference_ms = 0.0;      // rasterising and shading the accepted formulations
    double compare_ms = 0.0;        // comparing against them
    double diagnose_ms = 0.0;       // the mistake catalogue
};

Judgement judge(const Scene& scene, const FloatImage& raw, const Rgba8Image& shown, const Tolerance& tolerance,
                bool diagnose);

// A mistake explains an image when the student's image is close to it in
// absolute terms and much closer than to any accepted variant.
bool explains(const MistakeMatch& m, const CompareMetrics& closest_variant);

}  // namespace glint
