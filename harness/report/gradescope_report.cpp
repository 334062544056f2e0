#include "report/gradescope_report.hpp"

#include "outcome/outcome_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "report/outcome_text.hpp"
#include "report/student_answer.hpp"

namespace glint {

std::string markdown_text(std::string_view raw) {
    const std::string s = sanitise_text(raw);
    std::string out;
    for (char ch : s) {
        if (ch == '&') out += "&amp;";
        else if (ch == '<') out += "&lt;";
        else if (ch == '>') out += "&gt;";
        else if (ch == '\n') out += "  \n";  // a line break, not a new paragraph
        else if (std::strchr("\\`*_[]#|~!", ch) && ch != '\0') out += std::string("\\") + ch;  // emphasis, code, links, headings, tables
        else out += ch;
    }
    return out;
}

std::string markdown_code(std::string_view raw) {
    std::string s = sanitise_text(raw);
    while (!s.empty() && s.back() == '\n') s.pop_back();
    size_t longest = 0, run = 0;
    for (char ch : s) {
        run = ch == '`' ? run + 1 : 0;
        longest = std::max(longest, run);
    }
    const std::string fence(std::max<size_t>(3, longest + 1), '`');
    return fence + "text\n" + s + "\n" + fence + "\n";
}

namespace {

CaseForScore::Kind score_kind(Verdict v) {
    if (v == Verdict::passed) return CaseForScore::Kind::passed;
    if (v == Verdict::not_applicable) return CaseForScore::Kind::not_applicable;
    return CaseForScore::Kind::failed;
}

// "phong/stiff/light-far-away" → ["phong", "stiff"]: the folders a case lies in.
nlohmann::json case_tags(const std::string& name) {
    nlohmann::json tags = nlohmann::json::array();
    size_t start = 0;
    for (size_t slash; (slash = name.find('/', start)) != std::string::npos; start = slash + 1)
        tags.push_back(sanitise_text(name.substr(start, slash - start)));
    return tags;
}

std::string case_markdown(const CaseOutcome& c) {
    std::string out;
    if (!c.description.empty()) out += markdown_text(c.description) + "\n\n";
    if (c.verdict == Verdict::not_applicable) return out + "Not applicable: " + markdown_text(c.reason) + "\n";
    // A student reads this: the answer's words for the case, its figures, and no
    // cause per case (the run's diagnosis, in the top-level output, says it once).
    if (c.verdict != Verdict::passed) out += "**" + markdown_text(case_answer(c)) + "**\n\n";
    return out + markdown_code(case_details(c, false));
}

std::string points_text(double p) { return fmt::format("{}", round_points(p)); }

// The student's answer as the terminal prints it, a paragraph a line (the
// verdict is in the bold line above it).
std::string answer_markdown(const RunReport& r) {
    std::string out;
    const StudentAnswer answer = student_answer(r);
    for (const auto& line : answer.lines())
        if (line != answer.verdict) out += markdown_text(line) + "\n\n";
    return out;
}

}  // namespace

// NOLINTNEXTLINE(readability-function-size): Gradescope's results object, field by field in its schema's order
nlohmann::json to_gradescope_json(const RunReport& r, const CourseFile* course) {
    nlohmann::json tests = nlohmann::json::array();
    const double total = course ? course->total(r.task) : 0.0;
    double score = 0;
    const auto not_judged = [&](std::string message) {
        nlohmann::json t = {{"name", "shaders"},       {"score", 0},        {"max_score", course ? nlohmann::json(round_points(total)) : nlohmann::json(0)},
                            {"status", "failed"},      {"output", message}, {"output_format", "md"},
                            {"number", "1"}};
        if (course) t["visibility"] = "visible";
        tests.push_back(std::move(t));
    };
    if (r.any_rejected()) {
        std::string details;
        for (const auto& s : r.shaders) details += shader_details(s);
        not_judged("The shaders were rejected, so no case could run.\n\n" + markdown_code(details));
    } else if (r.any_cannot_check()) {
        not_judged("glint " + markdown_text(cannot_check_text(r)) + "\n");
    }
    std::optional<CourseScore> points;
    if (course && r.ran_cases()) {
        std::vector<CaseForScore> in;
        for (const auto& c : r.cases) in.push_back({c.name, score_kind(c.verdict)});
        points = score_cases(*course, r.task, in);
        score = points->earned;
    }
    for (size_t i = 0; i < r.cases.size(); ++i) {
        const CaseOutcome& c = r.cases[i];
        const bool na = c.verdict == Verdict::not_applicable;
        if (na && !course) continue;
        const bool passed = c.verdict == Verdict::passed || na;
        nlohmann::json test = {{"name", sanitise_text(c.name)},
                               {"status", passed ? "passed" : "failed"},
                               {"output", case_markdown(c)},
                               {"output_format", "md"},
                               {"tags", case_tags(c.name)},
                               {"number", std::to_string(tests.size() + 1)}};
        if (points) {
            const CaseScore& cs = points->cases[i];
            test["score"] = round_points(cs.points);
            test["max_score"] = round_points(cs.max_points);
            test["visibility"] = cs.visibility;
        } else if (course) {  // a pair that never ran: shown, worth nothing (the "shaders" test holds the total)
            test["score"] = 0;
            test["max_score"] = 0;
            test["visibility"] = course->case_visibility(c.name);
        } else {
            test["score"] = passed ? 1 : 0;
            test["max_score"] = 1;
            score += passed ? 1 : 0;
        }
        tests.push_back(std::move(test));
    }
    std::string output = fmt::format("**glint {}{}: {}**  \n{} of {} cases passed",
                                     markdown_text(r.command), r.task.empty() ? "" : " --task " + markdown_text(r.task),
                                     run_verdict_word(r), r.count(Verdict::passed),
                                     r.cases.size() - r.count(Verdict::not_applicable));
    if (const size_t na = r.count(Verdict::not_applicable)) output += fmt::format(" ({} not applicable)", na);
    output += "\n\n";
    if (course)
        output += fmt::format("Score: {} of {} points{}\n\n", points_text(score), points_text(total),
                              points && course->not_applicable == CourseFile::NotApplicable::spread &&
                                      r.count(Verdict::not_applicable)
                                  ? " (the points of cases that do not apply are shared among the others)"
                                  : "");
    output += answer_markdown(r);
    if (const std::string c = cannot_check_text(r); !c.empty()) output += markdown_text(c) + "\n\n";
    if (const std::string note = sixteen_bit_text(r); !note.empty()) output += markdown_text(note) + "\n\n";
    if (r.any_rejected()) {
        std::string details;
        for (const auto& s : r.shaders) details += shader_details(s);
        output += markdown_code(details);
    }
    nlohmann::json j = {{"score", course ? nlohmann::json(round_points(score)) : nlohmann::json(int(score))},
                        {"execution_time", std::round(r.wall_ms) / 1000.0},
                        {"output", output},
                        {"output_format", "md"},
                        {"test_output_format", "md"},
                        {"tests", tests}};
    if (course) {
        j["visibility"] = course->visibility;
        j["stdout_visibility"] = course->stdout_visibility;
    }
    return j;
}

std::string gradescope_text(const RunReport& report, const CourseFile* course) {
    return dump_json(to_gradescope_json(report, course), 2) + "\n";
}

std::string gradescope_input_error_text(const std::string& command, const std::string& task, const std::string& message,
                                        const CourseFile* course) {
    const std::string output = fmt::format("**glint {}{}: could not check the submission**\n\n{}", markdown_text(command),
                                           task.empty() ? "" : " --task " + markdown_text(task), markdown_code(message));
    const nlohmann::json max = course && !task.empty() ? nlohmann::json(round_points(course->total(task))) : nlohmann::json(0);
    nlohmann::json test = {{"name", "submission"}, {"score", 0},           {"max_score", max},
                           {"status", "failed"},   {"output", markdown_code(message)}, {"output_format", "md"},
                           {"number", "1"}};
    nlohmann::json j = {{"score", 0}, {"output", output}, {"output_format", "md"}, {"test_output_format", "md"},
                        {"tests", nlohmann::json::array({test})}};
    if (course) {
        j["visibility"] = course->visibility;
        j["stdout_visibility"] = course->stdout_visibility;
        j["tests"][0]["visibility"] = "visible";
    }
    return dump_json(j, 2) + "\n";
}

}  // namespace glint
