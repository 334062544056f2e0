#pragma once
// Student image against the CPU reference, pixel by pixel and coverage-aware:
// a fully covered pixel must match the reference's value; a partially covered
// one may match any value its candidates allow (another primitive, or the
// background); an uncovered one must be background.
#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "compare/shown_image.hpp"
#include "compare/student_image.hpp"
#include "case/tolerance.hpp"
#include "reference/reference_renderer.hpp"
#include "util/image.hpp"

namespace glint {

struct PixelReport {
    int x = 0, y = 0;            // image coordinates, y down from the top (as in the PNGs)
    glm::dvec3 expected{0.0};    // reference, 0..255
    glm::dvec3 actual{0.0};      // student's shown value, 0..255
    double error = 0.0;          // LSB
    std::string coverage;        // "full", "partial", "none"
};

struct CompareMetrics {
    size_t pixels = 0;
    double max_error = 0.0;      // LSB, best candidate per pixel
    double rmse = 0.0;           // LSB over all colour channels
    double p99_error = 0.0;      // LSB, 99th percentile of per-pixel error
    size_t failing = 0;          // beyond tolerance
    double failing_fraction = 0.0;
    size_t nan_inf = 0;          // NaN or Inf in the raw output where the reference is defined
    size_t full = 0, partial = 0, none = 0;
    size_t full_failing = 0;
    size_t judged = 0;           // pixels with a verdict (all but undefined and ill-conditioned ones)
    size_t undefined = 0;        // the reference meets an operation GLSL leaves undefined: no verdict
    uint8_t undefined_ops = 0;   // which ones (UndefinedOp bits)
    size_t ill_conditioned = 0;  // a correct fp32 evaluation may land anywhere: no verdict
    double max_spread = 0.0;     // LSB: the widest fp32 spread among judged pixels
    bool spread_estimated = false;  // false: the plain tolerance sufficed, no spread was needed
    size_t partial_exact_differs = 0;  // partial pixels whose exact-coverage value differs but a candidate matches
    std::vector<PixelReport> first_failures;  // up to 8
    bool passed = false;
};

enum class PixelStatus : uint8_t { judged, undefined, ill_conditioned };

struct CompareResult {
    CompareMetrics metrics;
    Image<double> error_map;  // per-pixel error in LSB (best candidate), NaN where the raw output was NaN/Inf
    Image<PixelStatus> status;
};

// Each candidate's tolerance is `tolerance.lsb` widened by its fp32 spread
// from `conditioning` (none: no widening). Pixels whose every candidate is
// undefined or ill-conditioned get no verdict and are counted instead.
// "normalize of a zero vector, pow(...)" for the UndefinedOp bits.
std::string undefined_ops_text(uint8_t ops);
// "stable" or "stiff" (fp32 spread past kStiffSpreadLsb) — or "within the plain
// tolerance" when no spread was needed — then "; N ill-conditioned and M undefined pixels".
inline constexpr double kStiffSpreadLsb = 1.0;
std::string stability_text(const CompareMetrics& m);

// NaN or Inf in the output: a failure at every judged pixel (a verdict), or a
// match where the formulation itself predicts NaN (diagnosing a mistake).
enum class NanOutput { fails, matches_nan };

// `pixels`: when given, only these pixels (indices y * width + x) are compared
// and counted, and only the metrics are computed (error_map and status stay
// empty, p99_error 0): a diagnosis screens its formulations on a sample, and the
// reference's colours elsewhere need not exist.
CompareResult compare_images(const StudentImage& student, const ReferenceImage& reference,
                             const Tolerance& tolerance, const Conditioning* conditioning = nullptr,
                             NanOutput nan_output = NanOutput::fails, const std::vector<uint32_t>* pixels = nullptr);

}  // namespace glint
