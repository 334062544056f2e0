#include "outcome/outcome_json.hpp"

#include "diagnose/material_parameter.hpp"
#include "util/base64.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace glint {
namespace {

// --cross-check browser: Chromium's WebGL 2 against llvmpipe, per class of pixel.
nlohmann::json cross_check_json(const BrowserAgreement& a) {
    return {{"browser", a.browser},
            {"sandboxed", a.sandboxed},
            {"chromium_user", a.chromium_user},
            {"threshold_lsb", a.threshold_lsb},
            {"max_full_lsb", a.max_full_lsb},
            {"max_edge_lsb", a.max_edge_lsb},
            {"full_pixels", a.full},
            {"edge_pixels", a.edge},
            {"full_differ", a.full_differ},
            {"background_differ", a.background_differ},
            {"edge_differ", a.edge_differ},
            {"near_edge_differ", a.near_edge_differ},
            {"shift_differ", a.shift_differ},
            {"undefined_differ", a.undefined_differ},
            {"max_flagged_lsb", a.max_flagged_lsb},
            {"implementation_dependent", a.implementation_dependent()}};
}

std::vector<std::string> edit_names(const std::vector<RepairEdit>& edits) {
    std::vector<std::string> out;
    out.reserve(edits.size());
    for (const RepairEdit e : edits) out.emplace_back(repair_edit_name(e));
    return out;
}

std::vector<RepairEdit> edits_from_names(const std::vector<std::string>& names) {
    std::vector<RepairEdit> out;
    for (const auto& n : names)
        if (const auto e = parse_repair_edit(n)) out.push_back(*e);
    return out;
}

// The catalogue's mistakes a failing case met: those explaining it, and those
// predicting too little of it to be held to it (written only when there are any).
void write_mistakes(const CaseOutcome& c, nlohmann::json& j) {
    nlohmann::json explaining = nlohmann::json::array();
    for (const auto& m : c.explaining)
        explaining.push_back({{"mistake", m.name}, {"description", m.description}, {"advice", m.advice},
                              {"undone_by", edit_names(m.undone_by)}, {"rmse_lsb", m.rmse},
                              {"failing_fraction", m.failing_fraction}});
    j["explained_by"] = explaining;
    if (!c.unpredicting.empty()) j["unpredicted_by"] = c.unpredicting;
}

PixelReport pixel_report_from_json(const nlohmann::json& p) {
    PixelReport r;
    r.x = p.value("x", 0);
    r.y = p.value("y", 0);
    r.coverage = p.value("coverage", "");
    r.error = p.value("error_lsb", 0.0);
    const auto e = p.value("expected", std::vector<double>{0, 0, 0});
    const auto a = p.value("actual", std::vector<double>{0, 0, 0});
    if (e.size() == 3) r.expected = {e[0], e[1], e[2]};
    if (a.size() == 3) r.actual = {a[0], a[1], a[2]};
    return r;
}

void read_mistakes(const nlohmann::json& j, CaseOutcome& c) {
    for (const auto& e : j.value("explained_by", nlohmann::json::array()))
        c.explaining.push_back({e.value("mistake", ""), e.value("description", ""), e.value("rmse_lsb", 0.0),
                                e.value("failing_fraction", 0.0), e.value("advice", ""),
                                edits_from_names(e.value("undone_by", std::vector<std::string>{}))});
    c.unpredicting = j.value("unpredicted_by", std::vector<std::string>{});
}

static_assert(sizeof(Rgba8) == 4, "the shown image crosses the pipe as packed RGBA8");

nlohmann::json fit_json(const ParameterFit& f) {
    nlohmann::json params = nlohmann::json::array();
    for (const auto& p : f.parameters)
        params.push_back({{"name", std::string(parameter_name(p.parameter))}, {"fitted", p.fitted}, {"case", p.expected}, {"determined", p.determined}});
    std::vector<std::string> deviations;
    for (const Deviation d : f.deviations) deviations.emplace_back(deviation_name(d));
    return {{"parameters", params}, {"specular_tint", f.specular_tint}, {"rmse_lsb", f.rmse},
            {"failing_fraction", f.failing_fraction}, {"pixels", f.pixels}, {"explains", f.explains},
            {"deviations", deviations}, {"text", f.text()}};
}

ParameterFit fit_from_json(const nlohmann::json& j) {
    ParameterFit f;
    // The child's own names: one this build does not know is dropped, as a value it cannot stand for.
    for (const auto& p : j.value("parameters", nlohmann::json::array()))
        if (const auto parameter = parse_parameter(p.value("name", "")))
            f.parameters.push_back({*parameter, p.value("fitted", 0.0), p.value("case", 0.0), p.value("determined", false)});
    f.specular_tint = j.value("specular_tint", 0.0);
    f.rmse = j.value("rmse_lsb", 0.0);
    f.failing_fraction = j.value("failing_fraction", 0.0);
    f.pixels = j.value("pixels", size_t(0));
    f.explains = j.value("explains", false);
    for (const auto& name : j.value("deviations", std::vector<std::string>{}))
        if (const auto d = parse_deviation(name)) f.deviations.push_back(*d);
    return f;
}

nlohmann::json fit_ratios_json(const std::map<Parameter, double>& ratios) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [p, ratio] : ratios) out[std::string(parameter_name(p))] = ratio;
    return out;
}

nlohmann::json diagnostic_json(const Diagnostic& d) {
    return {{"origin", d.origin}, {"file", d.file}, {"line", d.line}, {"severity", d.severity},
            {"message", d.message}, {"source", d.quoted}, {"hint", d.hint}};
}

}  // namespace

nlohmann::json case_to_json(const CaseOutcome& c, bool with_shown) {
    nlohmann::json j{{"name", c.name},
                     {"description", c.description},
                     {"task", std::string(task_info(c.task).name)},
                     {"verdict", std::string(verdict_name(c.verdict))},
                     {"reason", c.reason},
                     {"warnings", c.warnings},
                     {"notes", c.notes},
                     {"timings_ms",
                      {{"glslang", c.times.glslang_ms},
                       {"driver_compile_link", c.times.driver_ms},
                       {"render_readback", c.times.render_ms},
                       {"reference", c.times.reference_ms},
                       {"compare", c.times.compare_ms},
                       {"diagnose", c.times.diagnose_ms},
                       {"total", c.times.total_ms()}}}};
    if (!c.sanitizer.empty()) {
        nlohmann::json s = nlohmann::json::array();
        for (const auto& f : c.sanitizer)
            s.push_back({{"operation", f.operation}, {"file", f.file}, {"line", f.line}, {"pixels", f.pixels},
                         {"decided_pixels", f.decided}});
        j["sanitizer"] = s;
    }
    if (c.verdict == Verdict::passed || c.verdict == Verdict::failed) {
        const auto& m = c.metrics;
        nlohmann::json failures = nlohmann::json::array();
        for (const auto& p : m.first_failures)
            failures.push_back({{"x", p.x}, {"y", p.y}, {"coverage", p.coverage}, {"error_lsb", p.error},
                                {"expected", {p.expected.r, p.expected.g, p.expected.b}},
                                {"actual", {p.actual.r, p.actual.g, p.actual.b}}});
        j["variant"] = c.variant;
        j["closest_variant_rmse_lsb"] = c.closest_variant_rmse;
        j["closest_variant_failing_fraction"] = c.closest_variant_failing_fraction;
        if (c.fit) j["fit"] = fit_json(*c.fit);
        write_mistakes(c, j);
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
                        {"judged_pixels", m.judged},
                        {"undefined_pixels", m.undefined},
                        {"undefined_ops", undefined_ops_text(m.undefined_ops)},
                        {"undefined_ops_bits", m.undefined_ops},
                        {"ill_conditioned_pixels", m.ill_conditioned},
                        {"max_fp32_spread_lsb", m.max_spread},
                        {"fp32_spread_estimated", m.spread_estimated},
                        {"stability", stability_text(m)},
                        {"partial_exact_differs", m.partial_exact_differs},
                        {"first_failures", failures}};
        j["raw"] = {{"negative", c.raw.negative}, {"above_one", c.raw.above_one}, {"nan", c.raw.nan},
                    {"inf", c.raw.inf}, {"alpha_not_one", c.raw.alpha_not_one}};
        if (c.reference_drift) j["reference_drift_pixels"] = *c.reference_drift;
        if (const auto& a = c.cross_check)
            j["cross_check"] = cross_check_json(*a);
        if (c.at_16_bits)
            j["at_16_bits"] = {{"passed", c.at_16_bits->passed}, {"max_error_lsb", c.at_16_bits->max_error},
                               {"failing_pixels", c.at_16_bits->failing}};
    }
    if (with_shown && !c.shown.pixels.empty())
        j["shown_rgba8"] = {{"width", c.shown.width}, {"height", c.shown.height},
                            {"base64", encode_base64(reinterpret_cast<const uint8_t*>(c.shown.pixels.data()), c.shown.size() * sizeof(Rgba8))}};
    return j;
}

nlohmann::json facts_to_json(const ShaderFacts& f, const LightUniforms& light) {
    nlohmann::json unwritten = nlohmann::json::array();
    for (const auto& v : f.unwritten_varyings) unwritten.push_back({{"name", v.name}, {"line", v.line}});
    return {{"analysed", f.analysed},
            {"unwritten_varyings", unwritten},
            {"output_written", f.output_written},
            {"output_uniforms", f.output_uniforms},
            {"declared_uniforms", f.declared_uniforms},
            {"light_placement_uniforms", light.placement},
            {"light_colour_uniforms", light.colour}};
}

void facts_from_json(const nlohmann::json& j, ShaderFacts& f, LightUniforms& light) {
    if (!j.is_object()) return;
    f.analysed = j.value("analysed", false);
    for (const auto& v : j.value("unwritten_varyings", nlohmann::json::array()))
        if (v.is_object()) f.unwritten_varyings.push_back({v.value("name", ""), v.value("line", 0)});
    f.output_written = j.value("output_written", false);
    f.output_uniforms = j.value("output_uniforms", std::vector<std::string>{});
    f.declared_uniforms = j.value("declared_uniforms", std::vector<std::string>{});
    light.placement = j.value("light_placement_uniforms", std::vector<std::string>{});
    light.colour = j.value("light_colour_uniforms", std::vector<std::string>{});
}

nlohmann::json shader_to_json(const ShaderReport& s) {
    nlohmann::json diags = nlohmann::json::array();
    for (const auto& d : s.diagnostics) diags.push_back(diagnostic_json(d));
    return {{"vertex", s.vertex}, {"fragment", s.fragment}, {"glsl_version", s.version},
            {"rejected", s.rejected}, {"diagnostics", diags}, {"warnings", s.warnings},
            {"cannot_check", s.cannot_check}, {"asks_reduced_precision", s.asks_reduced_precision},
            {"rejected_as_written", s.rejected_as_written},
            {"facts", facts_to_json(s.facts, s.light)},
            {"timings_ms", {{"glslang", s.glslang_ms}, {"driver_compile_link", s.driver_ms}}}};
}

// NOLINTNEXTLINE(readability-function-size): one line per field of the case's JSON; split, the schema scatters
CaseOutcome case_from_json(const nlohmann::json& j) {
    CaseOutcome c;
    c.name = j.value("name", "");
    c.description = j.value("description", "");
    c.task = parse_task(j.value("task", "lambert")).value_or(Task::lambert);
    c.verdict = parse_verdict(j.value("verdict", "error")).value_or(Verdict::error);
    c.reason = j.value("reason", "");
    c.warnings = j.value("warnings", std::vector<std::string>{});
    c.notes = j.value("notes", std::vector<std::string>{});
    if (j.contains("sanitizer") && j["sanitizer"].is_array())
        for (const auto& f : j["sanitizer"])
            c.sanitizer.push_back({f.value("operation", ""), f.value("file", ""), f.value("line", 0),
                                   f.value("pixels", size_t(0)), f.value("decided_pixels", size_t(0))});
    c.variant = j.value("variant", "");
    c.closest_variant_rmse = j.value("closest_variant_rmse_lsb", 0.0);
    c.closest_variant_failing_fraction = j.value("closest_variant_failing_fraction", 0.0);
    if (j.contains("fit") && j["fit"].is_object()) c.fit = fit_from_json(j["fit"]);
    if (j.contains("tolerance")) {
        c.tolerance.lsb = j["tolerance"].value("lsb", c.tolerance.lsb);
        c.tolerance.max_failing_pixels = j["tolerance"].value("max_failing_pixels", 0L);
        c.tolerance.coverage_margin = j["tolerance"].value("coverage_margin_px", c.tolerance.coverage_margin);
    }
    if (j.contains("reference_drift_pixels")) c.reference_drift = j["reference_drift_pixels"].get<size_t>();
    if (j.contains("at_16_bits")) {
        const auto& h = j["at_16_bits"];
        c.at_16_bits = SixteenBitRun{h.value("passed", false), h.value("max_error_lsb", 0.0), h.value("failing_pixels", size_t(0))};
    }
    if (j.contains("raw")) {
        const auto& r = j["raw"];
        c.raw = {r.value("negative", size_t(0)), r.value("above_one", size_t(0)), r.value("nan", size_t(0)),
                 r.value("inf", size_t(0)), r.value("alpha_not_one", size_t(0))};
    }
    if (j.contains("timings_ms")) {
        const auto& t = j["timings_ms"];
        c.times = {t.value("glslang", 0.0), t.value("driver_compile_link", 0.0), t.value("render_readback", 0.0),
                   t.value("reference", 0.0), t.value("compare", 0.0), t.value("diagnose", 0.0)};
    }
    if (j.contains("metrics")) {
        const auto& m = j["metrics"];
        c.metrics.pixels = m.value("pixels", size_t(0));
        c.metrics.max_error = m.value("max_error_lsb", 0.0);
        c.metrics.rmse = m.value("rmse_lsb", 0.0);
        c.metrics.p99_error = m.value("p99_error_lsb", 0.0);
        c.metrics.failing = m.value("failing_pixels", size_t(0));
        c.metrics.failing_fraction = m.value("failing_fraction", 0.0);
        c.metrics.nan_inf = m.value("nan_inf_pixels", size_t(0));
        c.metrics.full_failing = m.value("full_failing", size_t(0));
        c.metrics.judged = m.value("judged_pixels", size_t(0));
        c.metrics.undefined = m.value("undefined_pixels", size_t(0));
        c.metrics.undefined_ops = m.value("undefined_ops_bits", uint8_t(0));
        c.metrics.ill_conditioned = m.value("ill_conditioned_pixels", size_t(0));
        c.metrics.max_spread = m.value("max_fp32_spread_lsb", 0.0);
        c.metrics.spread_estimated = m.value("fp32_spread_estimated", false);
        c.metrics.partial_exact_differs = m.value("partial_exact_differs", size_t(0));
        if (m.contains("coverage")) {
            c.metrics.full = m["coverage"].value("full", size_t(0));
            c.metrics.partial = m["coverage"].value("partial", size_t(0));
            c.metrics.none = m["coverage"].value("none", size_t(0));
        }
        c.metrics.passed = c.verdict == Verdict::passed;
        for (const auto& p : m.value("first_failures", nlohmann::json::array()))
            c.metrics.first_failures.push_back(pixel_report_from_json(p));
    }
    read_mistakes(j, c);
    if (const auto it = j.find("shown_rgba8"); it != j.end() && it->is_object()) {
        const int w = it->value("width", 0), h = it->value("height", 0);
        const std::vector<uint8_t> bytes = decode_base64(it->value("base64", ""));
        if (w > 0 && h > 0 && bytes.size() == size_t(w) * size_t(h) * 4) {
            c.shown = Rgba8Image(w, h);
            std::memcpy(c.shown.pixels.data(), bytes.data(), bytes.size());
        }
    }
    return c;
}

ShaderReport shader_from_json(const nlohmann::json& j) {
    ShaderReport s;
    s.vertex = j.value("vertex", "");
    s.fragment = j.value("fragment", "");
    s.version = j.value("glsl_version", "");
    s.rejected = j.value("rejected", false);
    s.warnings = j.value("warnings", std::vector<std::string>{});
    s.cannot_check = j.value("cannot_check", "");
    s.asks_reduced_precision = j.value("asks_reduced_precision", false);
    s.rejected_as_written = j.value("rejected_as_written", "");
    if (j.contains("facts")) facts_from_json(j["facts"], s.facts, s.light);
    for (const auto& d : j.value("diagnostics", nlohmann::json::array()))
        s.diagnostics.push_back({d.value("origin", ""), d.value("file", ""), d.value("line", 0), d.value("severity", ""),
                                 d.value("message", ""), d.value("source", ""), d.value("hint", "")});
    if (j.contains("timings_ms")) {
        s.glslang_ms = j["timings_ms"].value("glslang", 0.0);
        s.driver_ms = j["timings_ms"].value("driver_compile_link", 0.0);
    }
    return s;
}

namespace {

// The same fields as the text report's closing table, slowest case first.
nlohmann::json accounting_json(const RunReport& r) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto* c : r.by_total_time())
        out.push_back({{"case", c->name}, {"verdict", std::string(verdict_name(c->verdict))},
                       {"max_error_lsb", c->metrics.max_error}, {"rmse_lsb", c->metrics.rmse},
                       {"failing_fraction", c->metrics.failing_fraction}, {"gl_ms", c->times.render_ms},
                       {"reference_ms", c->times.reference_ms}, {"total_ms", c->times.total_ms()}});
    return out;
}

nlohmann::json candidate_json(const std::optional<RepairCandidate>& c, bool with_sources) {
    if (!c || c->changes.empty()) return nullptr;
    nlohmann::json changes = nlohmann::json::array();
    for (const RepairChange& ch : c->changes)
        changes.push_back({{"edit", ch.edit}, {"file", ch.file}, {"line", ch.line}, {"column", ch.column},
                           {"before", ch.before}, {"after", ch.after}});
    // The first change at the top level: most repairs are one edit.
    const RepairChange& first = c->changes.front();
    nlohmann::json out = {{"file", first.file}, {"line", first.line}, {"column", first.column},
                          {"before", first.before}, {"after", first.after}, {"edit", first.edit},
                          {"changes", changes}, {"cases_passing", c->cases_passing}, {"cases_total", c->cases_total}};
    if (with_sources) {
        out["vertex"] = c->vertex;
        out["fragment"] = c->fragment;
    }
    return out;
}

std::optional<RepairCandidate> candidate_from_json(const nlohmann::json& j) {
    if (!j.is_object()) return std::nullopt;
    RepairCandidate c;
    for (const auto& ch : j.value("changes", nlohmann::json::array()))
        c.changes.push_back({ch.value("edit", ""), ch.value("file", ""), ch.value("line", 0), ch.value("column", 0),
                             ch.value("before", ""), ch.value("after", "")});
    c.cases_passing = j.value("cases_passing", size_t(0));
    c.cases_total = j.value("cases_total", size_t(0));
    c.vertex = j.value("vertex", "");
    c.fragment = j.value("fragment", "");
    if (c.changes.empty()) return std::nullopt;
    return c;
}

nlohmann::json phase_json(const PhaseCost& p) { return {{"wall", p.wall_ms}, {"cpu", p.cpu_ms}}; }

PhaseCost phase_from_json(const nlohmann::json& j) {
    if (!j.is_object()) return {};
    return {j.value("wall", 0.0), j.value("cpu", 0.0)};
}

nlohmann::json cost_json(const RepairCost& c) {
    return {{"prepare", phase_json(c.prepare)},    {"render", phase_json(c.render)},
            {"sanitized", phase_json(c.sanitized)}, {"judge", phase_json(c.judge)},
            {"glslang", c.glslang_ms},               {"driver", c.driver_ms},
            {"reused_judgements", c.reused}};
}

nlohmann::json search_json(const RepairResult& r) {
    return {{"candidates", r.candidates}, {"compiled", r.compiled}, {"renders", r.renders}, {"ms", r.ms},
            {"cpu_ms", r.cpu_ms}, {"stopped", r.stopped}, {"capped", r.capped},
            {"timings_ms", cost_json(r.cost)}};
}

}  // namespace

nlohmann::json repair_to_json(const RepairResult& r, bool with_sources) {
    nlohmann::json out = search_json(r);
    out["fix"] = candidate_json(r.fix, with_sources);
    out["closer"] = candidate_json(r.closer, with_sources);
    return out;
}

RepairResult repair_from_json(const nlohmann::json& j) {
    RepairResult r;
    if (!j.is_object()) return r;
    r.fix = candidate_from_json(j.value("fix", nlohmann::json()));
    r.closer = candidate_from_json(j.value("closer", nlohmann::json()));
    r.candidates = j.value("candidates", size_t(0));
    r.compiled = j.value("compiled", size_t(0));
    r.renders = j.value("renders", size_t(0));
    r.ms = j.value("ms", 0.0);
    r.cpu_ms = j.value("cpu_ms", 0.0);
    r.stopped = j.value("stopped", "");
    r.capped = j.value("capped", false);
    if (const auto t = j.find("timings_ms"); t != j.end() && t->is_object()) {
        r.cost.prepare = phase_from_json(t->value("prepare", nlohmann::json()));
        r.cost.render = phase_from_json(t->value("render", nlohmann::json()));
        r.cost.sanitized = phase_from_json(t->value("sanitized", nlohmann::json()));
        r.cost.judge = phase_from_json(t->value("judge", nlohmann::json()));
        r.cost.glslang_ms = t->value("glslang", 0.0);
        r.cost.driver_ms = t->value("driver", 0.0);
        r.cost.reused = t->value("reused_judgements", size_t(0));
    }
    return r;
}

nlohmann::json to_json(const RunReport& r) {
    nlohmann::json shaders = nlohmann::json::array();
    for (const auto& s : r.shaders) shaders.push_back(shader_to_json(s));
    nlohmann::json cases = nlohmann::json::array();
    for (const auto& c : r.cases) cases.push_back(case_to_json(c));
    nlohmann::json diagnosis = nullptr;
    if (r.diagnosis)
        diagnosis = {{"mistake", r.diagnosis->name.empty() ? nlohmann::json() : nlohmann::json(r.diagnosis->name)},
                     {"description", r.diagnosis->description},
                     {"advice", r.diagnosis->advice},
                     {"undone_by", edit_names(r.diagnosis->undone_by)},
                     {"rmse_lsb", r.diagnosis->rmse},
                     {"closest_variant_rmse_lsb", r.diagnosis->closest_variant_rmse},
                     {"also_possible", r.diagnosis->also_possible},
                     {"fit", fit_ratios_json(r.diagnosis->fit_ratios)},
                     {"fit_text", r.diagnosis->fit_text}};
    nlohmann::json sixteen = nullptr;
    if (const auto s = r.sixteen_bit())
        sixteen = {{"cases", s->cases}, {"would_fail", s->would_fail}, {"worst_lsb", s->worst_lsb},
                   {"worst_case", s->worst_case}, {"rejected_as_written", s->rejected}, {"not_run", s->missing},
                   {"text", sixteen_bit_text(r)}};
    return {{"tool", "glint"},
            {"command", r.command},
            {"task", r.task},
            {"gl", {{"vendor", r.gl.vendor}, {"renderer", r.gl.renderer}, {"version", r.gl.version}, {"platform", r.gl.platform}}},
            {"shaders", shaders},
            {"cases", cases},
            {"accounting", accounting_json(r)},
            {"diagnosis", diagnosis},
            {"cannot_check", cannot_check_text(r)},
            {"at_16_bits", sixteen},
            {"fix", r.repair ? candidate_json(r.repair->fix, false) : nlohmann::json()},
            {"closer", r.repair ? candidate_json(r.repair->closer, false) : nlohmann::json()},
            {"repair_search", r.repair ? search_json(*r.repair) : nlohmann::json()},
            {"summary",
             {{"passed", r.count(Verdict::passed)},
              {"failed", r.count(Verdict::failed)},
              {"timed_out", r.count(Verdict::timed_out)},
              {"crashed", r.count(Verdict::crashed)},
              {"not_applicable", r.count(Verdict::not_applicable)},
              {"errors", r.count(Verdict::error)},
              {"exit_code", exit_status(r.exit_code())},
              {"verdict", std::string(run_verdict_word(r))},
              {"wall_ms", r.wall_ms}}}};
}

}  // namespace glint
