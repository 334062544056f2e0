#pragma once
// The words the HTML, JUnit and Gradescope reports share for a run and its
// cases, in plain text (no markup), and escaping for untrusted text (shader
// messages and quoted source lines come from students).
#include <string>
#include <string_view>

#include "outcome/run_report.hpp"

namespace glint {

// The check's diagnosis in one line of words, as the student's answer has it
// ("diagnosis: <what is wrong>", mistakes that give the same image joined by
// "or", or that no mistake is named); "" when no case failed a comparison.
std::string run_diagnosis_text(const RunReport& r);

// The diagnosis's figures, for --verbose: "diagnosis figures: RMSE 1.07 LSB against
// this mistake, 1.76 LSB against the closest accepted formulation; also explained by: ...".
std::string diagnosis_figures_text(const RunReport& r);

// Whether a failing case's closest accepted formulation tells anything: not
// when it is the reference itself (the figures are already against it).
bool names_closest_variant(const CaseOutcome& c);

// "3 passed, 2 failed, 1 not applicable".
std::string run_counts_text(const RunReport& r);

// Everything known about a case, one fact a line: verdict, variant, explaining
// mistakes, metrics, reason, warnings, first failing pixels, timings. With
// causes false, the lines that name causes per case (the closest accepted
// formulation, the mistakes that explain it, the parameter fit) are left out:
// a text a student reads says the cause once, as the run's diagnosis.
// (A case's headline is the student answer's case_answer, student_answer.hpp.)
std::string case_details(const CaseOutcome& c, bool causes = true);

// The parameter fit of a failing case, one line: "ka 0.000 (case 0.100), kd 0.700 (case
// 0.700), ...; residual 0.31 LSB; explains the image: ka fitted 0.000, case 0.100: the ambient term is missing".
std::string fit_line(const ParameterFit& fit);

// "closest accepted formulation: specular*objectColor (RMSE 3.10 LSB, 12.50% failing)".
std::string closest_variant_text(const CaseOutcome& c);

// A shader pair's diagnostics (FILE:LINE: severity: message, quoted line) and warnings.
std::string shader_details(const ShaderReport& s);

// The first error diagnostic of a rejected shader pair, one line; "" when none.
std::string first_shader_error(const RunReport& r);

// Replaces invalid UTF-8 and control characters other than \t \n \r with U+FFFD.
std::string sanitise_text(std::string_view s);

// sanitise_text, then & < > " ' as character references: safe in HTML and
// XML 1.0 text and attribute values.
std::string escape_markup(std::string_view s);

}  // namespace glint
