#pragma once
// One submission's grade, from how its `glint check` child ended and the JSON
// report it wrote; and the summary CSV of a whole run.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "check/submission.hpp"

namespace glint {

enum class GradeVerdict { pass, fail, rejected, input_error, timed_out, crashed, cannot_check };
// "pass", "fail", "rejected", "input-error", "timed-out", "crashed", "cannot-check"
std::string_view grade_verdict_name(GradeVerdict v);

// How a `glint check` child ended.
struct CheckExit {
    enum class Kind { exited, signalled, watchdog } kind = Kind::exited;
    int code = 0;        // exited
    int signal = 0;      // signalled
    double limit_s = 0;  // watchdog: how long it was given
};

struct GradeResult {
    std::string submission;
    GradeVerdict verdict = GradeVerdict::input_error;
    size_t cases_passed = 0;
    size_t cases_total = 0;  // applicable cases (not "n/a")
    double score = 0.0;      // cases_passed / cases_total, 0 when none ran
    std::string diagnosis;   // the check's diagnosis, the shader error, or what went wrong
    double wall_s = 0.0;     // the only timing: summary.csv and index.html leave it out
    std::string folder;      // the folder's own bytes: OUT/<folder>/ holds its files
    // Every case the check reported, with check.json's verdict word ("pass", "FAIL", "n/a", ...).
    std::vector<std::pair<std::string, std::string>> cases;
    std::optional<double> points, max_points;  // with a course file (grade --config)
    // grade --cross-check: "2 of 27 implementation-dependent", or "not run" (output.txt says why).
    std::optional<std::string> cross_check;
};

// The verdict from its name; nullopt for an unknown one.
std::optional<GradeVerdict> parse_grade_verdict(std::string_view name);

// `report` is the child's --json (nullopt when it wrote none or it does not
// parse); `output` is what it printed (for the message of an input error).
GradeResult classify_check(const Submission& s, const CheckExit& exit, const std::optional<nlohmann::json>& report,
                           std::string_view output);

// From the check's --json: how many of its cross-checked cases the browser
// showed otherwise ("N of M implementation-dependent"); "not run" when none was.
std::string cross_check_of(const nlohmann::json& report);

// A submission that could not be run (no shaders, ambiguous files).
GradeResult invalid_submission(const Submission& s);

// submission,verdict,cases_passed,cases_total,score,diagnosis — one row per result, in the order given;
// with points (a course file) also points,max_points before the diagnosis, and with a cross-check
// (grade --cross-check) cross_check before it. No timing column.
std::string summary_csv(const std::vector<GradeResult>& results);

// A CSV field: quoted when it has to be, newlines folded, and a leading
// = + - @ defused so a spreadsheet never reads a student's text as a formula.
std::string csv_field(std::string_view text);

}  // namespace glint
