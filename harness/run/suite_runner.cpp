#include "run/suite_runner.hpp"

#include <algorithm>

#include "report/image_report.hpp"
#include "report/json_report.hpp"
#include "run/shader_under_test.hpp"
#include "util/error.hpp"
#include "util/stopwatch.hpp"

namespace glint {
namespace {

// One renderer per context for the life of the process, like the context
// itself: its GL objects (framebuffer, uploaded meshes) belong to that context.
GlRenderer& renderer_for(GlApi api) {
    static GlRenderer* renderers[2] = {nullptr, nullptr};
    GlRenderer*& slot = renderers[api == GlApi::gles3 ? 0 : 1];
    if (!slot) slot = new GlRenderer();
    return *slot;
}

void emit(const RunOptions& o, const nlohmann::json& event) { send_progress(o.progress_fd, dump_json(event)); }

void run_group(const SuiteGroup& g, const RunOptions& options, RunReport& report) {
    auto shader = prepare_shader(g.shaders, g.binds);
    report.gl = shader->gl;
    emit(options, {{"event", "gl"}, {"vendor", report.gl.vendor}, {"renderer", report.gl.renderer},
                   {"version", report.gl.version}, {"platform", report.gl.platform}});
    ShaderReport sr{g.shaders.vertex.name, g.shaders.fragment.name, shader->validation.version.str(),
                    shader->rejected(), shader->validation.diagnostics, shader->binding.warnings,
                    shader->glslang_ms, shader->driver_ms};
    sr.diagnostics.insert(sr.diagnostics.end(), shader->driver_diagnostics.begin(), shader->driver_diagnostics.end());
    emit(options, {{"event", "shader"}, {"shader", shader_to_json(sr)}});
    report.shaders.push_back(std::move(sr));
    if (shader->rejected()) return;
    GlRenderer& renderer = renderer_for(api_for(shader->validation.version));
    for (const CaseFile* c : g.cases) {
        emit(options, {{"event", "case_start"}, {"name", c->name}});
        CaseOutcome outcome = run_case(*shader, *c, renderer, options);
        if (!options.image_dir.empty()) write_case_images(options.image_dir, outcome);
        emit(options, {{"event", "case"}, {"case", case_to_json(outcome)}});
        report.cases.push_back(std::move(outcome));
    }
}

// Rebuilds a group's part of the report from the child's progress lines; a
// child that did not finish leaves its current case timed out or crashed and
// the cases after it not run.
void collect_group(const SuiteGroup& g, const ChildOutcome& child, RunReport& report) {
    std::string current, child_error, input_error, output_error;
    std::vector<CaseOutcome> done;
    for (const auto& line : child.lines) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded()) continue;
        const std::string event = j.value("event", "");
        if (event == "gl") report.gl = {j.value("vendor", ""), j.value("renderer", ""), j.value("version", ""), j.value("platform", "")};
        if (event == "shader") report.shaders.push_back(shader_from_json(j["shader"]));
        if (event == "case_start") current = j.value("name", "");
        if (event == "case") {
            done.push_back(case_from_json(j["case"]));
            current.clear();
        }
        if (event == "error") child_error = j.value("message", "");
        if (event == "input_error") input_error = j.value("message", "");
        if (event == "output_error") output_error = j.value("message", "");
    }
    if (!input_error.empty()) throw InputError(input_error);
    if (!output_error.empty()) throw OutputError(output_error);
    const bool finished = child.kind == ChildOutcome::Kind::exited && child.exit_code == 0;
    const Verdict interrupted = child.kind == ChildOutcome::Kind::timed_out ? Verdict::timed_out : Verdict::crashed;
    const std::string why = child.describe() + (child_error.empty() ? "" : ": " + child_error);
    const bool rejected = !report.shaders.empty() && report.shaders.back().rejected && current.empty() && done.empty();
    bool reached = false;
    for (const CaseFile* c : g.cases) {
        auto it = std::find_if(done.begin(), done.end(), [&](const auto& o) { return o.name == c->name; });
        if (it != done.end()) {
            report.cases.push_back(std::move(*it));
            continue;
        }
        if (finished || rejected) continue;  // a rejected shader runs no case
        CaseOutcome o;
        o.name = c->name;
        o.description = c->description;
        o.task = c->task;
        o.tolerance = c->tolerance;
        if (!reached && (current.empty() || c->name == current)) {
            o.verdict = interrupted;
            o.reason = current.empty() ? why + " before the first case (compiling the shaders)" : why;
            reached = true;
        } else {
            o.verdict = Verdict::not_run;
            o.reason = "the check stopped at an earlier case";
        }
        report.cases.push_back(std::move(o));
    }
}

}  // namespace

RunReport run_suite(const std::vector<SuiteGroup>& groups, const RunOptions& options) {
    Stopwatch wall;
    RunReport report;
    for (const auto& g : groups) run_group(g, options, report);
    report.diagnosis = combined_diagnosis(report.cases);
    report.wall_ms = wall.ms();
    return report;
}

RunReport run_suite_isolated(const std::vector<SuiteGroup>& groups, const RunOptions& options,
                             const IsolationLimits& limits) {
    Stopwatch wall;
    RunReport report;
    for (const auto& g : groups) {
        const ChildOutcome child = run_isolated(
            [&](int fd) {
                RunOptions child_options = options;
                child_options.progress_fd = fd;
                RunReport partial;
                try {
                    run_group(g, child_options, partial);
                } catch (const InputError& e) {
                    send_progress(fd, dump_json(nlohmann::json{{"event", "input_error"}, {"message", e.what()}}));
                }
                return 0;
            },
            limits);
        collect_group(g, child, report);
    }
    report.diagnosis = combined_diagnosis(report.cases);
    report.wall_ms = wall.ms();
    return report;
}

}  // namespace glint
