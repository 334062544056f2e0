#include "report/junit_report.hpp"

#include <chrono>
#include <ctime>
#include <sstream>

#include <fmt/format.h>

#include "report/outcome_text.hpp"
#include "report/student_answer.hpp"
#include "report/text_report.hpp"

namespace glint {
namespace {

std::string attr(std::string_view name, std::string_view value) {
    return fmt::format(" {}=\"{}\"", name, escape_markup(value));
}

std::string seconds(double ms) { return fmt::format("{:.3f}", ms / 1000.0); }

std::string timestamp_now() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    ::gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
    return buf;
}

std::string task_of(const RunReport& r, const CaseOutcome& c) {
    return r.task.empty() ? std::string(task_info(c.task).name) : r.task;
}

}  // namespace

std::string to_junit_xml(const RunReport& r) {
    size_t failures = 0, errors = 0, skipped = 0;
    for (const auto& c : r.cases) {
        if (c.verdict == Verdict::error) ++errors;
        else if (c.verdict == Verdict::not_applicable || c.verdict == Verdict::not_run) ++skipped;
        else if (is_failure(c.verdict)) ++failures;
    }
    const bool rejected = r.any_rejected();
    const bool unchecked = !rejected && r.any_cannot_check();
    const size_t tests = r.cases.size() + (rejected || unchecked ? 1 : 0);
    failures += rejected ? 1 : 0;
    errors += unchecked ? 1 : 0;
    const std::string suite = "glint " + r.command + (r.task.empty() ? "" : " --task " + r.task);

    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    const std::string counts = fmt::format(" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" time=\"{}\"",
                                           tests, failures, errors, skipped, seconds(r.wall_ms));
    x += "<testsuites" + attr("name", "glint") + counts + ">\n";
    x += "  <testsuite" + attr("name", suite) + counts + attr("timestamp", timestamp_now()) + ">\n";
    x += "    <properties>\n";
    const auto property = [&](std::string_view name, std::string_view value) {
        x += "      <property" + attr("name", name) + attr("value", value) + "/>\n";
    };
    property("verdict", run_verdict_word(r));
    if (const std::string d = run_diagnosis_text(r); !d.empty()) property("diagnosis", d);
    if (r.diagnosis && !r.diagnosis->name.empty()) property("mistake", r.diagnosis->name);
    if (const std::string note = sixteen_bit_text(r); !note.empty()) property("at_16_bits", note);
    if (!r.task.empty()) property("task", r.task);
    if (!r.gl.renderer.empty()) property("gl", r.gl.renderer + " | " + r.gl.version);
    for (const auto& s : r.shaders) {
        property("vertex_shader", s.vertex);
        property("fragment_shader", s.fragment);
    }
    x += "    </properties>\n";

    if (rejected) {
        std::string details;
        double ms = 0.0;
        for (const auto& s : r.shaders) {
            details += shader_details(s);
            ms += s.glslang_ms + s.driver_ms;
        }
        const std::string task = r.task.empty() ? "shaders" : r.task;
        x += "    <testcase" + attr("classname", task) + attr("name", "shaders") + attr("time", seconds(ms)) + ">\n";
        x += "      <failure" + attr("type", "rejected") + attr("message", "shader rejected: " + first_shader_error(r)) +
             ">" + escape_markup(details) + "</failure>\n";
        x += "    </testcase>\n";
    } else if (r.any_cannot_check()) {
        const std::string why = cannot_check_text(r);
        x += "    <testcase" + attr("classname", r.task.empty() ? "shaders" : r.task) + attr("name", "shaders") +
             attr("time", "0.000") + ">\n";
        x += "      <error" + attr("type", "cannot-check") + attr("message", why) + ">" + escape_markup(why) +
             "</error>\n";
        x += "    </testcase>\n";
    }
    for (const auto& c : r.cases) {
        x += "    <testcase" + attr("classname", task_of(r, c)) + attr("name", c.name) +
             attr("time", seconds(c.times.total_ms())) + ">\n";
        // The student answer's words for the case; the body keeps every figure, for CI logs.
        const std::string message = case_answer(c);
        if (c.verdict == Verdict::not_applicable || c.verdict == Verdict::not_run) {
            // not run: the check stopped at an earlier case, whose <failure> says why
            x += "      <skipped" + attr("message", message) + "/>\n";
        } else if (c.verdict == Verdict::error) {
            x += "      <error" + attr("type", verdict_name(c.verdict)) + attr("message", message) + ">" +
                 escape_markup(case_details(c)) + "</error>\n";
        } else if (is_failure(c.verdict)) {
            x += "      <failure" + attr("type", verdict_name(c.verdict)) + attr("message", message) + ">" +
                 escape_markup(case_details(c)) + "</failure>\n";
        }
        x += "    </testcase>\n";
    }
    std::ostringstream text;
    write_text_report(text, r, false, true);  // CI logs keep every figure
    x += "    <system-out>" + escape_markup(text.str()) + "</system-out>\n";
    x += "  </testsuite>\n</testsuites>\n";
    return x;
}

}  // namespace glint
