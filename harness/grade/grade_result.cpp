#include "grade/grade_result.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>

#include <fmt/format.h>

#include "outcome/exit_code.hpp"
#include "report/course_file.hpp"
#include "report/outcome_text.hpp"
#include "util/printable.hpp"

namespace glint {

std::string_view grade_verdict_name(GradeVerdict v) {
    switch (v) {
        case GradeVerdict::pass: return "pass";
        case GradeVerdict::fail: return "fail";
        case GradeVerdict::rejected: return "rejected";
        case GradeVerdict::input_error: return "input-error";
        case GradeVerdict::timed_out: return "timed-out";
        case GradeVerdict::crashed: return "crashed";
        case GradeVerdict::cannot_check: return "cannot-check";
    }
    return "?";
}

std::optional<GradeVerdict> parse_grade_verdict(std::string_view name) {
    for (GradeVerdict v : {GradeVerdict::pass, GradeVerdict::fail, GradeVerdict::rejected, GradeVerdict::input_error,
                           GradeVerdict::timed_out, GradeVerdict::crashed, GradeVerdict::cannot_check})
        if (grade_verdict_name(v) == name) return v;
    return std::nullopt;
}

namespace {

std::string one_line(std::string_view text, size_t limit = 400) {
    std::string out;
    for (char ch : text) {
        if (ch == '\n' || ch == '\r' || ch == '\t') {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += ch;
        }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    if (out.size() > limit) out = out.substr(0, limit) + "...";
    return sanitise_text(out);
}

// What glint said went wrong: its last "glint: ..." message with the indented
// lines that continue it, else CLI11's first line.
std::string error_line(std::string_view output) {
    std::istringstream in{std::string(output)};
    std::string line, glint_message, first;
    bool continuing = false;
    while (std::getline(in, line)) {
        if (line.rfind("glint: ", 0) == 0) {
            glint_message = line.substr(7);
            continuing = true;
            continue;
        }
        if (continuing && !line.empty() && (line[0] == ' ' || line[0] == '\t')) {
            glint_message += ' ';
            glint_message.append(line, line.find_first_not_of(" \t"), std::string::npos);
            continue;
        }
        continuing = false;
        if (first.empty() && line.find_first_not_of(" \t\r") != std::string::npos &&
            line.rfind("Run with --help", 0) != 0)
            first = line;
    }
    return one_line(!glint_message.empty() ? glint_message : first);
}

std::string diagnosis_of(const nlohmann::json& report) {
    const auto& d = report.value("diagnosis", nlohmann::json());
    if (d.is_object()) {
        if (d.value("mistake", nlohmann::json()).is_string()) return d.value("description", "");
        std::string all;
        for (const auto& m : d.value("also_possible", nlohmann::json::array()))
            if (m.is_string()) all += (all.empty() ? "" : "; ") + m.get<std::string>();
        if (!all.empty()) return "one of: " + all;
    }
    return "";
}

std::string first_shader_error(const nlohmann::json& report) {
    for (const auto& s : report.value("shaders", nlohmann::json::array())) {
        if (!s.is_object() || !s.value("rejected", false)) continue;
        for (const auto& d : s.value("diagnostics", nlohmann::json::array())) {
            if (!d.is_object() || d.value("severity", "") != "error") continue;
            const std::string file = d.value("file", "");
            const int line = d.value("line", 0);
            const std::string where = file.empty() ? "" : line > 0 ? fmt::format("{}:{}: ", file, line) : file + ": ";
            return where + d.value("message", "");
        }
        return "shader rejected";
    }
    return "";
}

}  // namespace

std::string cross_check_of(const nlohmann::json& report) {
    size_t checked = 0, flagged = 0;
    for (const auto& c : report.value("cases", nlohmann::json::array())) {
        if (!c.is_object() || !c.contains("cross_check") || !c["cross_check"].is_object()) continue;
        ++checked;
        flagged += c["cross_check"].value("implementation_dependent", false);
    }
    return checked ? fmt::format("{} of {} implementation-dependent", flagged, checked) : "not run";
}

GradeResult invalid_submission(const Submission& s) {
    GradeResult r;
    r.submission = printable(s.name);  // a folder name is the student's bytes: ESC shown, not obeyed
    r.folder = s.name;
    r.verdict = GradeVerdict::input_error;
    r.diagnosis = one_line(s.problem);
    return r;
}

GradeResult classify_check(const Submission& s, const CheckExit& exit, const std::optional<nlohmann::json>& report,
                           std::string_view output) {
    GradeResult r;
    r.submission = printable(s.name);  // a folder name is the student's bytes: ESC shown, not obeyed
    r.folder = s.name;
    const bool have = report && report->is_object();
    std::string first_failure_reason;
    bool timed_out = false, crashed = false, any_compared_failure = false;
    std::string interruption;
    if (have) {
        for (const auto& c : report->value("cases", nlohmann::json::array())) {
            if (!c.is_object()) continue;
            const std::string v = c.value("verdict", "");
            r.cases.emplace_back(sanitise_text(c.value("name", "")), v);
            if (v == "n/a") continue;
            ++r.cases_total;
            if (v == "pass") ++r.cases_passed;
            if (v == "FAIL") any_compared_failure = true;
            const std::string reason = c.value("reason", "");
            const std::string where = c.value("name", "") + ": " + reason;
            if (v == "TIMEOUT" && !timed_out) {
                timed_out = true;
                if (interruption.empty()) interruption = where;
            }
            if (v == "CRASH" && !crashed) {
                crashed = true;
                if (interruption.empty()) interruption = where;
            }
            if (first_failure_reason.empty() && v != "pass" && v != "not run" && !reason.empty())
                first_failure_reason = where;
        }
    }
    r.score = r.cases_total ? double(r.cases_passed) / double(r.cases_total) : 0.0;
    const std::string export_prefix =
        s.kind == Submission::Kind::project ? fmt::format("ShaderLabWeb export {}: ", s.project.string()) : "";

    switch (exit.kind) {
        case CheckExit::Kind::watchdog:
            r.verdict = GradeVerdict::timed_out;
            r.diagnosis = fmt::format("glint check did not finish within {:.0f} s and was killed", exit.limit_s);
            break;
        case CheckExit::Kind::signalled: {
            const char* name = sigabbrev_np(exit.signal);
            r.verdict = GradeVerdict::crashed;
            r.diagnosis = fmt::format("glint check died (signal {}, SIG{})", exit.signal, name ? name : "?");
            break;
        }
        case CheckExit::Kind::exited:
            switch (static_cast<ExitCode>(exit.code)) {
                case ExitCode::pass:
                    r.verdict = GradeVerdict::pass;
                    break;
                case ExitCode::fail:
                    r.verdict = timed_out ? GradeVerdict::timed_out : crashed ? GradeVerdict::crashed : GradeVerdict::fail;
                    if (timed_out || crashed) {
                        r.diagnosis = interruption;
                    } else if (have) {
                        r.diagnosis = diagnosis_of(*report);
                        if (r.diagnosis.empty())
                            r.diagnosis = any_compared_failure || first_failure_reason.empty()
                                              ? "no known mistake explains the failing images"
                                              : first_failure_reason;
                    }
                    break;
                case ExitCode::rejected:
                    r.verdict = GradeVerdict::rejected;
                    r.diagnosis = have ? first_shader_error(*report) : "";
                    if (r.diagnosis.empty()) r.diagnosis = error_line(output);
                    break;
                case ExitCode::usage:
                    r.verdict = GradeVerdict::input_error;
                    r.diagnosis = export_prefix + error_line(output);
                    break;
                case ExitCode::cannot_check:  // e.g. a texture the task does not provide: not the student's fault, nor a pass
                    r.verdict = GradeVerdict::cannot_check;
                    r.diagnosis = have ? report->value("cannot_check", "") : "";
                    if (r.diagnosis.empty()) r.diagnosis = "cannot check: " + error_line(output);
                    break;
                default:
                    r.verdict = GradeVerdict::crashed;
                    r.diagnosis = fmt::format("glint check exited with code {}: {}", exit.code, error_line(output));
            }
    }
    r.diagnosis = one_line(r.diagnosis);
    return r;
}

std::string csv_field(std::string_view text) {
    std::string s = one_line(text, std::string::npos);
    if (!s.empty() && std::strchr("=+-@", s[0])) s = "'" + s;
    if (s.find_first_of(",\"") == std::string::npos && (s.empty() || (s.front() != ' ' && s.back() != ' '))) return s;
    std::string out = "\"";
    for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
}

std::string summary_csv(const std::vector<GradeResult>& results) {
    const bool points = std::any_of(results.begin(), results.end(), [](const GradeResult& r) { return r.max_points.has_value(); });
    const bool cross = std::any_of(results.begin(), results.end(), [](const GradeResult& r) { return r.cross_check.has_value(); });
    std::string out = std::string("submission,verdict,cases_passed,cases_total,score,") +
                      (points ? "points,max_points," : "") + (cross ? "cross_check," : "") + "diagnosis\n";
    for (const auto& r : results) {
        out += fmt::format("{},{},{},{},{:.3f},", csv_field(r.submission), grade_verdict_name(r.verdict), r.cases_passed,
                           r.cases_total, r.score);
        if (points) out += fmt::format("{},{},", round_points(r.points.value_or(0.0)), round_points(r.max_points.value_or(0.0)));
        if (cross) out += csv_field(r.cross_check.value_or("")) + ",";
        out += csv_field(r.diagnosis) + "\n";
    }
    return out;
}

}  // namespace glint
