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
#include "diagnose/diagnosis.hpp"
#include "diagnose/judge.hpp"
#include "diagnose/sanitizer_verdict.hpp"
#include "outcome/verdict.hpp"
#include "reference/rasteriser.hpp"
#include "util/image.hpp"

namespace glint {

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
    double closest_variant_rmse = 0.0;            // failed: the closest accepted formulation's own figures
    double closest_variant_failing_fraction = 0.0;
    std::vector<MistakeMatch> explaining;  // known mistakes that explain a failing image
    std::vector<std::string> unpredicting; // mistakes that predict too little of it to be judged (judge.hpp)
    std::optional<ParameterFit> fit;       // failed: the material parameters that explain the image best
    Tolerance tolerance;
    CompareMetrics metrics;          // passed: against the matched formulation; failed: against the reference
    RawAnomalies raw;
    StageTimes times;
    std::vector<std::string> warnings;
    // What a correct shader gets too (a raw channel above 1 or below 0, which the
    // canvas clamps; pixels the reference leaves without a verdict): for --verbose,
    // JSON and HTML, not for the student's default text.
    std::vector<std::string> notes;
    std::optional<size_t> reference_drift;  // pixels where the CPU reference no longer reproduces references/
    std::optional<BrowserAgreement> cross_check;  // --cross-check browser: Chromium's WebGL 2 against llvmpipe
    std::optional<SixteenBitRun> at_16_bits;      // mediump/lowp shaders: the verdict as written, at 16 bits
    // The shader sanitizer (diagnose/sanitizer_verdict.hpp): each undefined operation of the student's
    // own shader this case met, where, at how many pixels, and how many judged pixels it decides.
    std::vector<SanitizerFinding> sanitizer;

    // For reports (empty when the case did not render).
    Rgba8Image shown;
    DoubleImage reference;
    Image<double> error_map;
    Image<Coverage> coverage;
};

// What the check's diagnosis reads of a case.
CaseEvidence evidence_of(const CaseOutcome& c);
std::vector<CaseEvidence> evidence_of(const std::vector<CaseOutcome>& cases);

}  // namespace glint
