#include "report/gradescope_report.hpp"

#include "outcome/outcome_json.hpp"

#include <cmath>

#include <fmt/format.h>

#include "report/outcome_text.hpp"

namespace glint {

nlohmann::json to_gradescope_json(const RunReport& r, const std::string& images_dir) {
    nlohmann::json tests = nlohmann::json::array();
    int score = 0, max_score = 0;
    if (r.any_rejected()) {
        std::string details;
        for (const auto& s : r.shaders) details += shader_details(s);
        tests.push_back({{"name", "shaders"}, {"score", 0}, {"max_score", 0}, {"status", "failed"},
                         {"output", sanitise_text("The shaders were rejected, so no case could run.\n" + details)}});
    } else if (r.any_cannot_check()) {
        tests.push_back({{"name", "shaders"}, {"score", 0}, {"max_score", 0}, {"status", "failed"},
                         {"output", sanitise_text("glint " + cannot_check_text(r) + "\n")}});
    }
    for (const auto& c : r.cases) {
        if (c.verdict == Verdict::not_applicable) continue;
        const bool passed = c.verdict == Verdict::passed;
        score += passed ? 1 : 0;
        ++max_score;
        std::string details = case_details(c);
        nlohmann::json test = {{"name", sanitise_text(c.name)},
                               {"score", passed ? 1 : 0},
                               {"max_score", 1},
                               {"status", passed ? "passed" : "failed"}};
        if (!images_dir.empty() && (c.verdict == Verdict::passed || c.verdict == Verdict::failed)) {
            const std::string where = images_dir + "/" + c.name;
            details += fmt::format("\nimages: {}/result.png (the shader), reference.png, error.png\n", where);
            test["extra_data"] = {{"images", sanitise_text(where)}};
        }
        test["output"] = sanitise_text(details);
        tests.push_back(std::move(test));
    }
    std::string output = fmt::format("glint {}{}: {}\n{} of {} cases passed", r.command,
                                     r.task.empty() ? "" : " --task " + r.task, run_verdict_word(r), score, max_score);
    if (const size_t na = r.count(Verdict::not_applicable)) output += fmt::format(" ({} not applicable)", na);
    output += "\n";
    if (const std::string d = run_diagnosis_text(r); !d.empty()) output += d + "\n";
    if (const std::string c = cannot_check_text(r); !c.empty()) output += c + "\n";
    if (const std::string note = sixteen_bit_text(r); !note.empty()) output += note + "\n";
    if (r.any_rejected())
        for (const auto& s : r.shaders) output += shader_details(s);
    if (!images_dir.empty()) output += fmt::format("report with every image: {}/index.html\n", images_dir);
    return {{"score", score},
            {"execution_time", std::round(r.wall_ms) / 1000.0},
            {"output", sanitise_text(output)},
            {"output_format", "text"},
            {"test_output_format", "text"},
            {"tests", tests}};
}

std::string gradescope_text(const RunReport& report, const std::string& images_dir) {
    return dump_json(to_gradescope_json(report, images_dir), 2) + "\n";
}

std::string gradescope_input_error_text(const std::string& command, const std::string& task, const std::string& message) {
    const std::string output = fmt::format("glint {}{}: could not check the submission\n{}\n", command,
                                           task.empty() ? "" : " --task " + task, message);
    const nlohmann::json j = {{"score", 0},
                              {"output", sanitise_text(output)},
                              {"output_format", "text"},
                              {"tests", nlohmann::json::array({{{"name", "submission"},
                                                                {"score", 0},
                                                                {"max_score", 0},
                                                                {"status", "failed"},
                                                                {"output", sanitise_text(message)}}})}};
    return dump_json(j, 2) + "\n";
}

}  // namespace glint
