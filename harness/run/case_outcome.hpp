#pragma once
// What running one case produced: the verdict, the error metrics beside the
// stage timings, warnings, and the images a report shows.
#include <optional>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "compare/image_compare.hpp"
#include "compare/shown_image.hpp"
#include "crosscheck/agreement.hpp"
#include "diagnose/judge.hpp"
#include "reference/rasteriser.hpp"
#include "util/image.hpp"

namespace glint {

// timed_out and crashed come from the supervisor when the isolated child
// running a student's shader hangs or dies; they fail the case like `failed`.
enum class Verdict { passed, failed, not_applicable, error, timed_out, crashed, not_run };
bool is_failure(Verdict v);
std::string_view verdict_name(Verdict v);
std::optional<Verdict> parse_verdict(std::string_view name);

struct StageTimes {
    double glslang_ms = 0.0;    // per shader pair, shown on every case it ran
    double driver_ms = 0.0;     // driver compile + link, per shader pair
    double render_ms = 0.0;     // uniform upload, draw, readback
    double reference_ms = 0.0;  // CPU reference
    double compare_ms = 0.0;
    double diagnose_ms = 0.0;   // the mistake catalogue, failing cases only
    double total_ms() const { return render_ms + reference_ms + compare_ms + diagnose_ms; }
};

struct CaseOutcome {
    std::string name;
    std::string description;
    Task task = Task::lambert;
    Verdict verdict = Verdict::error;
    std::string reason;              // why not applicable, or the error
    std::string variant;             // the accepted variant matched (or, on failure, the closest one)
    double closest_variant_rmse = 0.0;            // failed: the closest accepted formulation's own figures
    double closest_variant_failing_fraction = 0.0;
    std::vector<MistakeMatch> explaining;  // known mistakes that explain a failing image
    std::optional<ParameterFit> fit;       // failed: the material parameters that explain the image best
    Tolerance tolerance;
    CompareMetrics metrics;          // passed: against the matched formulation; failed: against the reference
    RawAnomalies raw;
    StageTimes times;
    std::vector<std::string> warnings;
    std::optional<size_t> reference_drift;  // pixels where the CPU reference no longer reproduces references/
    std::optional<BrowserAgreement> cross_check;  // --cross-check browser: Chromium's WebGL 2 against llvmpipe

    // For reports (empty when the case did not render).
    Rgba8Image shown;
    DoubleImage reference;
    Image<double> error_map;
    Image<Coverage> coverage;
};

}  // namespace glint
