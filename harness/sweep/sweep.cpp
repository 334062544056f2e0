#include "sweep/sweep.hpp"

#include <algorithm>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compare/image_compare.hpp"
#include "compare/student_image.hpp"
#include "gl/gl_renderer.hpp"
#include "reference/reference_renderer.hpp"
#include "run/case_runner.hpp"
#include "run/shader_under_test.hpp"
#include "util/error.hpp"
#include "util/stopwatch.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

Task task_or_throw(std::string_view name, std::string_view spec) {
    const auto t = parse_task(name);
    if (!t)
        throw InputError(fmt::format("--series {}: \"{}\" is not one of lambert, gouraud, phong, blinn-phong, flat", spec, name));
    return *t;
}

std::string sanitise(std::string s) {
    for (char& c : s)
        if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ';';
    return s;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void fill_measurement_from_json(SweepRow& row, const nlohmann::json& j) {
    row.vertices = j.value("vertices", size_t(0));
    row.triangles = j.value("triangles", size_t(0));
    row.width = j.value("width", 0);
    row.height = j.value("height", 0);
    row.rmse = j.value("rmse", 0.0);
    row.max = j.value("max", 0.0);
    row.p99 = j.value("p99", 0.0);
    row.failing_fraction = j.value("failing_fraction", 0.0);
    row.gl_ms = j.value("gl_ms", 0.0);
    row.reference_ms = j.value("reference_ms", 0.0);
    row.status = j.value("ok", false) ? PointStatus::ok : PointStatus::error;
    row.message = j.value("message", "");
}

void take_measurement(SweepRow& row, const SweepRow& m) {
    row.vertices = m.vertices;
    row.triangles = m.triangles;
    row.width = m.width;
    row.height = m.height;
    row.rmse = m.rmse;
    row.max = m.max;
    row.p99 = m.p99;
    row.failing_fraction = m.failing_fraction;
    row.gl_ms = m.gl_ms;
    row.reference_ms = m.reference_ms;
    row.status = m.status;
    row.message = m.message;
}

nlohmann::json measurement_to_json(const SweepRow& row) {
    return {{"event", "point"},       {"vertices", row.vertices}, {"triangles", row.triangles},
            {"width", row.width},     {"height", row.height},     {"rmse", row.rmse},
            {"max", row.max},         {"p99", row.p99},           {"failing_fraction", row.failing_fraction},
            {"gl_ms", row.gl_ms},     {"reference_ms", row.reference_ms},
            {"ok", row.status == PointStatus::ok}, {"message", row.message}};
}

std::string rejection_text(const SweepSeries& s, const ShaderUnderTest& shader) {
    std::string text = fmt::format("series \"{}\": the shader pair {} + {} was rejected:\n", s.label,
                                   s.shaders.vertex.name, s.shaders.fragment.name);
    for (const Diagnostic& d : shader.errors()) text += d.format() + "\n";
    return text;
}

// The point with the shader ready and a GL context current: geometry, the GL
// path `repeat` times after one untimed warm-up (mesh upload, llvmpipe's
// shader JIT, framebuffer allocation), then the truth `repeat` times.
SweepRow measure(const ShaderUnderTest& shader, GlRenderer& renderer, const SweepPlan& plan, const SweepSeries& s,
                 const CaseFile& base, double value) {
    const CaseFile c = apply_knob(base, plan.vary.knob, value);
    SweepRow row;
    row.width = c.scene.width;
    row.height = c.scene.height;
    if (c.mesh.needs_mesh_dir() && plan.mesh_dir.empty())
        throw InputError(fmt::format("case {} needs the OBJ mesh {}: say where it is with --meshes DIR", c.name, c.mesh.file));
    const Scene scene = build_scene_for(shader, c, plan.mesh_dir);
    row.vertices = scene.mesh->vertex_count();
    row.triangles = scene.mesh->triangle_count();
    if (!supports(light_support(shader.binding), scene.light.type))
        throw InputError(fmt::format("case {} has a {} light, which the shader pair of series \"{}\" does not take", c.name,
                                     scene.light.type == LightType::point ? "point" : "directional", s.label));
    try {
        const std::vector<UniformValue> uniforms = evaluate_uniforms(shader.binding, scene);
        GlRenderer::Output out = renderer.render(*shader.program, shader.binding, uniforms, scene.mesh, scene.width, scene.height);
        std::vector<double> gl_ms, ref_ms;
        for (int i = 0; i < plan.repeat; ++i) {
            Stopwatch t;
            out = renderer.render(*shader.program, shader.binding, uniforms, scene.mesh, scene.width, scene.height);
            gl_ms.push_back(t.ms());
        }
        const StudentImage student = student_image(std::move(out.raw), out.model_pass);
        const Scene truth = truth_scene(scene, s.against);
        const Formulation f = truth_formulation(s.against);
        ReferenceImage ref;
        for (int i = 0; i < plan.repeat; ++i) {
            Stopwatch t;
            ref = shade_reference(truth, rasterise_scene(truth, c.tolerance.coverage_margin), f);
            ref_ms.push_back(t.ms());
        }
        const CompareResult cmp = compare_images(student, ref, c.tolerance);
        row.rmse = cmp.metrics.rmse;
        row.max = cmp.metrics.max_error;
        row.p99 = cmp.metrics.p99_error;
        row.failing_fraction = cmp.metrics.failing_fraction;
        row.gl_ms = median(gl_ms);
        row.reference_ms = median(ref_ms);
        if (cmp.metrics.nan_inf) {
            row.status = PointStatus::error;
            row.message = fmt::format("{} px NaN or Inf in the raw output", cmp.metrics.nan_inf);
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        row.status = PointStatus::error;
        row.message = e.what();
    }
    return row;
}

struct Job {
    size_t case_index, series_index, value_index;
};

}  // namespace

SeriesSpec parse_series(std::string_view spec) {
    SeriesSpec out;
    const size_t colon = spec.find(':');
    const std::string_view head = spec.substr(0, colon);
    const size_t at = head.find('@');
    out.task = task_or_throw(head.substr(0, at), spec);
    if (at != std::string_view::npos) out.against = task_or_throw(head.substr(at + 1), spec);
    if (colon != std::string_view::npos) {
        const std::string_view files = spec.substr(colon + 1);
        const size_t sep = files.find(':');
        if (sep == std::string_view::npos || sep == 0 || sep + 1 == files.size() ||
            files.find(':', sep + 1) != std::string_view::npos)
            throw InputError(fmt::format("--series {}: expected TASK[@AGAINST][:VERT:FRAG]", spec));
        out.vert = std::string(files.substr(0, sep));
        out.frag = std::string(files.substr(sep + 1));
    }
    return out;
}

std::string series_label(const SeriesSpec& spec, Task against) {
    const std::string shader = spec.vert.empty() ? std::string(task_info(spec.task).name) : fs::path(spec.vert).stem().string();
    // Gouraud's truth is its model per fragment: say so, it is not Gouraud's own image.
    const std::string truth = against == Task::gouraud ? "per-fragment gouraud" : std::string(task_info(against).name);
    return sanitise(fmt::format("{} vs {}", shader, truth));
}

Scene truth_scene(const Scene& scene, Task against) {
    Scene truth = scene;
    truth.task = against;
    return truth;
}

Formulation truth_formulation(Task against) {
    Formulation f;
    f.name = "truth";
    if (evaluation_stage(against) == EvaluationStage::per_vertex) {
        f.geometry.stage = EvaluationStage::per_fragment;
        f.description = fmt::format("the {} model per fragment", task_info(against).name);
    } else {
        f.description = fmt::format("the {} reference", task_info(against).name);
    }
    return f;
}

void check_plan(const SweepPlan& plan) {
    if (plan.cases.empty()) throw InputError("glint sweep: no case (--case)");
    if (plan.series.empty()) throw InputError("glint sweep: no series (--task or --series)");
    if (plan.vary.values.empty()) throw InputError("glint sweep: no values to sweep (--vary)");
    if (plan.repeat < 1) throw InputError("--repeat must be at least 1");
    for (const CaseFile& c : plan.cases) {
        for (const SweepSeries& s : plan.series)
            for (Task t : {s.task, s.against})
                for (Param p : task_info(t).params)
                    if (!task_uses(c.task, p))
                        throw InputError(fmt::format("case {} (task {}) defines no {}, which series \"{}\" needs for {}", c.name,
                                                     task_info(c.task).name, param_name(p), s.label, task_info(t).name));
        for (double v : plan.vary.values) (void)apply_knob(c, plan.vary.knob, v);
    }
}

std::string_view point_status_name(PointStatus s) {
    switch (s) {
        case PointStatus::ok: return "ok";
        case PointStatus::error: return "error";
        case PointStatus::timed_out: return "timeout";
        case PointStatus::crashed: return "crash";
        case PointStatus::rejected: return "rejected";
        case PointStatus::not_run: return "not run";
    }
    return "?";
}

ExitCode SweepResult::exit_code() const {
    if (!rejections.empty()) return ExitCode::rejected;
    for (const auto& r : rows)
        if (r.status != PointStatus::ok) return ExitCode::fail;
    return ExitCode::pass;
}

SweepResult run_sweep(const SweepPlan& plan, bool isolate, const IsolationLimits& limits, const SweepProgress& progress) {
    check_plan(plan);
    std::vector<Job> jobs;
    for (size_t c = 0; c < plan.cases.size(); ++c)
        for (size_t s = 0; s < plan.series.size(); ++s)
            for (size_t v = 0; v < plan.vary.values.size(); ++v) jobs.push_back({c, s, v});

    // A case is called by its file's stem ("sphere-coarse") unless two cases share one.
    std::vector<std::string> case_titles;
    for (const CaseFile& c : plan.cases) case_titles.push_back(sanitise(fs::path(c.name).filename().string()));
    for (size_t a = 0; a < case_titles.size(); ++a)
        for (size_t b = 0; b < case_titles.size(); ++b)
            if (a != b && fs::path(plan.cases[a].name).filename() == fs::path(plan.cases[b].name).filename())
                case_titles[a] = sanitise(plan.cases[a].name);

    SweepResult result;
    std::vector<bool> rejected(plan.series.size(), false);
    std::map<std::pair<size_t, size_t>, std::string> stopped;  // (case, series) -> why its curve stopped

    // In this process (no isolation): each series' shader once, one renderer per context.
    std::map<size_t, std::unique_ptr<ShaderUnderTest>> shaders;
    std::map<GlApi, std::unique_ptr<GlRenderer>> renderers;

    for (size_t i = 0; i < jobs.size(); ++i) {
        const Job& job = jobs[i];
        const CaseFile& c = plan.cases[job.case_index];
        const SweepSeries& s = plan.series[job.series_index];
        const double value = plan.vary.values[job.value_index];
        SweepRow row;
        row.series = s.label;
        row.case_name = c.name;
        row.curve = plan.cases.size() > 1 ? fmt::format("{}: {}", case_titles[job.case_index], s.label) : s.label;
        row.series_index = job.series_index;
        row.case_index = job.case_index;
        row.task = s.task;
        row.against = s.against;
        row.knob = plan.vary.knob;
        row.value = value;
        if (progress) progress(i, jobs.size(), fmt::format("{} {}={}", row.curve, knob_name(plan.vary.knob), value));

        if (rejected[job.series_index]) {
            row.status = PointStatus::rejected;
            row.message = "the shader pair was rejected";
        } else if (auto it = stopped.find({job.case_index, job.series_index}); it != stopped.end()) {
            row.status = PointStatus::not_run;
            row.message = "the series stopped at an earlier point: " + it->second;
        } else if (!isolate) {
            auto& shader = shaders[job.series_index];
            if (!shader) {
                shader = prepare_shader(s.shaders, plan.binds);
                if (result.gl_renderer.empty()) result.gl_renderer = shader->gl.renderer;
                if (shader->rejected()) {
                    rejected[job.series_index] = true;
                    result.rejections.push_back(rejection_text(s, *shader));
                }
            }
            if (rejected[job.series_index]) {
                row.status = PointStatus::rejected;
                row.message = "the shader pair was rejected";
            } else {
                const GlApi api = api_for(shader->validation.version);
                GlContext::acquire(api);
                auto& renderer = renderers[api];
                if (!renderer) renderer = std::make_unique<GlRenderer>();
                take_measurement(row, measure(*shader, *renderer, plan, s, c, value));
            }
        } else {
            const ChildOutcome child = run_isolated(
                [&](int fd) {
                    try {
                        auto shader = prepare_shader(s.shaders, plan.binds);
                        send_progress(fd, nlohmann::json{{"event", "gl"}, {"renderer", shader->gl.renderer}}.dump());
                        if (shader->rejected()) {
                            send_progress(fd, nlohmann::json{{"event", "rejected"}, {"text", rejection_text(s, *shader)}}.dump());
                            return 0;
                        }
                        GlRenderer renderer;
                        send_progress(fd, measurement_to_json(measure(*shader, renderer, plan, s, c, value)).dump());
                    } catch (const InputError& e) {
                        send_progress(fd, nlohmann::json{{"event", "input_error"}, {"message", e.what()}}.dump());
                    }
                    return 0;
                },
                limits);
            bool measured = false;
            std::string child_error;
            for (const std::string& line : child.lines) {
                const auto j = nlohmann::json::parse(line, nullptr, false);
                if (j.is_discarded()) continue;
                const std::string event = j.value("event", "");
                if (event == "gl" && result.gl_renderer.empty()) result.gl_renderer = j.value("renderer", "");
                if (event == "input_error") throw InputError(j.value("message", ""));
                if (event == "error") child_error = j.value("message", "");
                if (event == "rejected") {
                    rejected[job.series_index] = true;
                    result.rejections.push_back(j.value("text", ""));
                    row.status = PointStatus::rejected;
                    row.message = "the shader pair was rejected";
                    measured = true;
                }
                if (event == "point") {
                    fill_measurement_from_json(row, j);
                    measured = true;
                }
            }
            const bool finished = child.kind == ChildOutcome::Kind::exited && child.exit_code == 0;
            if (!finished || !measured) {
                row.status = child.kind == ChildOutcome::Kind::timed_out ? PointStatus::timed_out : PointStatus::crashed;
                row.message = child.describe() + (child_error.empty() ? "" : ": " + child_error);
                stopped[{job.case_index, job.series_index}] =
                    fmt::format("{} at {}={}", row.message, knob_name(plan.vary.knob), value);
            }
        }
        if (row.width == 0) {  // not measured: the geometry is still known
            const CaseFile at = apply_knob(c, plan.vary.knob, value);
            row.width = at.scene.width;
            row.height = at.scene.height;
            if (!at.mesh.needs_mesh_dir() || !plan.mesh_dir.empty()) {
                const auto mesh = build_mesh(at.mesh, plan.mesh_dir);
                row.vertices = mesh->vertex_count();
                row.triangles = mesh->triangle_count();
            }
        }
        result.rows.push_back(std::move(row));
    }
    for (auto& [api, renderer] : renderers) {
        GlContext::acquire(api);
        renderer.reset();
    }
    if (progress) progress(jobs.size(), jobs.size(), "");
    return result;
}

}  // namespace glint
