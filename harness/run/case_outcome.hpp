#pragma once
// What running one case produced: the verdict, the error metrics beside the
// stage timings, warnings, and the images a report shows.
#include <optional>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "compare/image_compare.hpp"
#include "compare/shown_image.hpp"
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

// The second run of a shader that asks for mediump or lowp: as written, which
// this llvmpipe evaluates at 16 bits as a phone or tablet does (desktop
// browsers, and the check's verdict, use fp32). It never changes the verdict.
struct SixteenBitRun {
    bool passed = false;
    double max_error = 0.0;  // LSB
    size_t failing = 0;      // pixels beyond tolerance
};

struct CaseOutcome {
    std::string name;
    std::string description;
    Task task = Task::lambert;
    Verdict verdict = Verdict::error;
    std::string reason;              // why not applicable, or the error
    std::string variant;             // the accepted variant matched (or, on failure, the closest one)
    double closest_variant_rmse = 0.0;
    std::vector<MistakeMatch> explaining;  // known mistakes that explain a failing image
    Tolerance tolerance;
    CompareMetrics metrics;
    RawAnomalies raw;
    StageTimes times;
    std::vector<std::string> warnings;
    std::optional<size_t> reference_drift;
    std::optional<SixteenBitRun> at_16_bits;  // pixels where the CPU reference no longer reproduces references/

    // For reports (empty when the case did not render).
    Rgba8Image shown;
    DoubleImage reference;
    Image<double> error_map;
    Image<Coverage> coverage;
};

}  // namespace glint
