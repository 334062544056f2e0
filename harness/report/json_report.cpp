#include "report/json_report.hpp"

namespace glint {
namespace {

nlohmann::json diagnostic_json(const Diagnostic& d) {
    return {{"origin", d.origin}, {"file", d.file}, {"line", d.line}, {"severity", d.severity},
            {"message", d.message}, {"source", d.quoted}};
}

nlohmann::json case_json(const CaseOutcome& c) {
    nlohmann::json j{{"name", c.name},
                     {"description", c.description},
                     {"task", std::string(task_info(c.task).name)},
                     {"verdict", std::string(verdict_name(c.verdict))},
                     {"reason", c.reason},
                     {"warnings", c.warnings},
                     {"timings_ms",
                      {{"glslang", c.times.glslang_ms},
                       {"driver_compile_link", c.times.driver_ms},
                       {"render_readback", c.times.render_ms},
                       {"reference", c.times.reference_ms},
                       {"compare", c.times.compare_ms},
                       {"diagnose", c.times.diagnose_ms},
                       {"total", c.times.total_ms()}}}};
    if (c.verdict == Verdict::passed || c.verdict == Verdict::failed) {
        const auto& m = c.metrics;
        nlohmann::json failures = nlohmann::json::array();
        for (const auto& p : m.first_failures)
            failures.push_back({{"x", p.x}, {"y", p.y}, {"coverage", p.coverage}, {"error_lsb", p.error},
                                {"expected", {p.expected.r, p.expected.g, p.expected.b}},
                                {"actual", {p.actual.r, p.actual.g, p.actual.b}}});
        j["variant"] = c.variant;
        j["closest_variant_rmse_lsb"] = c.closest_variant_rmse;
        nlohmann::json explaining = nlohmann::json::array();
        for (const auto& m : c.explaining)
            explaining.push_back({{"mistake", m.name}, {"description", m.description}, {"rmse_lsb", m.rmse},
                                  {"failing_fraction", m.failing_fraction}});
        j["explained_by"] = explaining;
        j["tolerance"] = {{"lsb", c.tolerance.lsb}, {"max_failing_pixels", c.tolerance.max_failing_pixels},
                          {"coverage_margin_px", c.tolerance.coverage_margin}};
        j["metrics"] = {{"pixels", m.pixels},
                        {"max_error_lsb", m.max_error},
                        {"rmse_lsb", m.rmse},
                        {"p99_error_lsb", m.p99_error},
                        {"failing_pixels", m.failing},
                        {"failing_fraction", m.failing_fraction},
                        {"nan_inf_pixels", m.nan_inf},
                        {"coverage", {{"full", m.full}, {"partial", m.partial}, {"none", m.none}}},
                        {"full_failing", m.full_failing},
                        {"partial_exact_differs", m.partial_exact_differs},
                        {"first_failures", failures}};
        j["raw"] = {{"negative", c.raw.negative}, {"above_one", c.raw.above_one}, {"nan", c.raw.nan},
                    {"inf", c.raw.inf}, {"alpha_not_one", c.raw.alpha_not_one}};
        if (c.reference_drift) j["reference_drift_pixels"] = *c.reference_drift;
    }
    return j;
}

}  // namespace

nlohmann::json to_json(const RunReport& r) {
    nlohmann::json shaders = nlohmann::json::array();
    for (const auto& s : r.shaders) {
        nlohmann::json diags = nlohmann::json::array();
        for (const auto& d : s.diagnostics) diags.push_back(diagnostic_json(d));
        shaders.push_back({{"vertex", s.vertex}, {"fragment", s.fragment}, {"glsl_version", s.version},
                           {"rejected", s.rejected}, {"diagnostics", diags}, {"warnings", s.warnings},
                           {"timings_ms", {{"glslang", s.glslang_ms}, {"driver_compile_link", s.driver_ms}}}});
    }
    nlohmann::json cases = nlohmann::json::array();
    for (const auto& c : r.cases) cases.push_back(case_json(c));
    nlohmann::json diagnosis = nullptr;
    if (r.diagnosis)
        diagnosis = {{"mistake", r.diagnosis->name.empty() ? nlohmann::json() : nlohmann::json(r.diagnosis->name)},
                     {"description", r.diagnosis->description},
                     {"rmse_lsb", r.diagnosis->rmse},
                     {"closest_variant_rmse_lsb", r.diagnosis->closest_variant_rmse},
                     {"also_possible", r.diagnosis->also_possible}};
    return {{"tool", "glint"},
            {"command", r.command},
            {"task", r.task},
            {"gl", {{"vendor", r.gl.vendor}, {"renderer", r.gl.renderer}, {"version", r.gl.version}, {"platform", r.gl.platform}}},
            {"shaders", shaders},
            {"cases", cases},
            {"diagnosis", diagnosis},
            {"summary",
             {{"passed", r.count(Verdict::passed)},
              {"failed", r.count(Verdict::failed)},
              {"not_applicable", r.count(Verdict::not_applicable)},
              {"errors", r.count(Verdict::error)},
              {"exit_code", r.exit_code()},
              {"wall_ms", r.wall_ms}}}};
}

}  // namespace glint
