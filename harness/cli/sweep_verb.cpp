// glint sweep: one knob of a case varied; error against a truth and run time
// per point and series, as a CSV and a gnuplot plot.
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/verbs.hpp"
#include "sweep/progress_bar.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_output.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFooter = R"(Series: each curve is a shader pair of a task measured against a truth.
  --task T            the task's reference shaders (shaders/T.vert, .frag); repeatable, one curve each.
  --task T VERT FRAG  with exactly one --task: that shader pair instead.
  --series TASK[@AGAINST][:VERT:FRAG]
                      repeatable; AGAINST overrides --against for this curve; VERT:FRAG a shader pair.
  --against TASK      the truth of every series without @AGAINST (default: the series' own task).
The truth is the fp64 CPU reference of the model, per fragment where the task evaluates per vertex:
for gouraud that is the Phong model per fragment, on the same mesh, so a Gouraud curve measures the
per-vertex approximation alone. With several --case, every series runs on every case.
Knobs (--vary KNOB=V1,V2,... or KNOB=FROM:TO:xFACTOR, a geometric progression up to TO):
  tessellation  sphere: segments, rings = segments/2; torus: segments, sides = segments/2;
                cube, plane: subdivisions
  size          image width = height, pixels
  shininess     the specular exponent
  scale         the model's scale, (s, s, s)
Each point runs in its own child process (--timeout, --memory-limit); a hang or crash ends that
curve. Per point the GL path (render + readback) runs once untimed, then --repeat times; the truth
(rasterise + shade) --repeat times; the medians are reported.
Output: the CSV (series, knob, value, vertices, triangles, width, height, rmse_lsb, max_lsb, p99_lsb,
failing_fraction, gl_ms, reference_ms, case, task, against, status, message), FILE.gp next to it and
FILE.png drawn from it by gnuplot: error against the knob's measure and against GL time, log-log,
with the least-squares slope of each curve in the key (over --fit FROM:TO, knob values, if given).
Slopes are printed too.
Examples:
  glint sweep --task gouraud --task phong --against phong --case gouraud/sphere-coarse --vary tessellation=8:256:x2
  glint sweep --task gouraud my.vert my.frag --case gouraud/sphere-fine --vary size=64,128,256 -o out/size.csv
Exit codes: 0 every point measured, 1 a point failed (GL error, NaN, timeout, crash), 2 a shader
pair was rejected, 3 usage or input error.)";

struct SweepArgs {
    std::string root, meshes;
    std::vector<std::string> cases, tasks, series, binds;
    std::string vert, frag, against, vary, output = "sweep.csv", title, metric = "rmse", fit;
    int repeat = 5;
    double timeout_s = 60.0;
    double memory_limit_mib = 8192;
    bool no_isolation = false, no_plot = false;
};

Task task_arg(const std::string& name, const char* flag) {
    const auto t = parse_task(name);
    if (!t) throw InputError(fmt::format("{} {}: not one of lambert, gouraud, phong, blinn-phong, flat", flag, name));
    return *t;
}

CaseFile load_case(const DataPaths& paths, const std::string& arg) {
    if (fs::is_regular_file(arg)) return parse_case_file(arg, paths.cases());
    fs::path named = paths.cases() / arg;
    if (named.extension() != ".toml") named += ".toml";
    if (fs::is_regular_file(named)) return parse_case_file(named, paths.cases());
    throw InputError(fmt::format("--case {}: no such case file, nor {}", arg, named.string()));
}

std::string fmt_opt(const std::optional<double>& v) { return slope_text(v); }

void print_summary(std::ostream& out, const SweepPlan& plan, const SweepResult& r, const FitRange& fit) {
    const Knob knob = plan.vary.knob;
    size_t w = 6;
    for (const auto& row : r.rows) w = std::max(w, row.curve.size());
    out << fmt::format("{:<{}}  {:>12}  {:>8}  {:>9}  {:>9}  {:>8}  {:>8}  {:>8}  {:>8}  {:>9}  {:>9}  {}\n", "series", w,
                       knob_name(knob), "vertices", "triangles", "image", "rmse", "max", "p99", "failing", "gl_ms",
                       "ref_ms", "status");
    for (const auto& row : r.rows) {
        const std::string size = fmt::format("{}x{}", row.width, row.height);
        if (row.status == PointStatus::ok)
            out << fmt::format("{:<{}}  {:>12g}  {:>8}  {:>9}  {:>9}  {:>8.3f}  {:>8.3f}  {:>8.3f}  {:>7.3f}%  {:>9.3f}  {:>9.3f}  ok\n",
                               row.curve, w, row.value, row.vertices, row.triangles, size, row.rmse, row.max, row.p99,
                               100.0 * row.failing_fraction, row.gl_ms, row.reference_ms);
        else
            out << fmt::format("{:<{}}  {:>12g}  {:>8}  {:>9}  {:>9}  {}: {}\n", row.curve, w, row.value, row.vertices,
                               row.triangles, size, point_status_name(row.status), row.message);
    }
    const std::string_view m = knob_measure_name(knob);
    const bool all = fit.from <= 0.0 && !std::isfinite(fit.to);
    out << fmt::format("\nfitted slopes, least squares on log-log (error ~ x^slope, LSB){}:\n",
                       all ? std::string() : fmt::format(", over {} {:g}..{:g}", knob_name(knob), fit.from, fit.to));
    out << fmt::format("{:<{}}  {:>6}  {:>13}  {:>13}  {:>13}  {:>10}  {:>10}  {:>11}  {:>10}  {:>14}  {:>15}\n", "series", w,
                       "points", fmt::format("rmse/{}", m), fmt::format("max/{}", m), fmt::format("p99/{}", m), "rmse/gl_ms",
                       "max/gl_ms", "rmse/ref_ms", "max/ref_ms", fmt::format("gl_ms/{}", m), fmt::format("ref_ms/{}", m));
    for (const auto& c : fit_slopes(r.rows, fit))
        out << fmt::format("{:<{}}  {:>6}  {:>13}  {:>13}  {:>13}  {:>10}  {:>10}  {:>11}  {:>10}  {:>14}  {:>15}\n", c.curve, w,
                           c.points, fmt_opt(c.vs_measure[0]), fmt_opt(c.vs_measure[1]), fmt_opt(c.vs_measure[2]),
                           fmt_opt(c.vs_gl[0]), fmt_opt(c.vs_gl[1]), fmt_opt(c.vs_reference[0]),
                           fmt_opt(c.vs_reference[1]), fmt_opt(c.gl_vs_measure), fmt_opt(c.reference_vs_measure));
}

ExitCode run_sweep_verb(const SweepArgs& a) {
    const DataPaths paths = resolve_paths(a.root, a.meshes);
    SweepPlan plan;
    plan.vary = parse_vary(a.vary);
    plan.repeat = a.repeat;
    plan.binds = parse_bind_flags(a.binds);
    plan.mesh_dir = paths.meshes;
    const auto metric = parse_sweep_metric(a.metric);
    if (!metric) throw InputError(fmt::format("--metric {}: not one of rmse, max, p99", a.metric));
    const FitRange fit = a.fit.empty() ? FitRange{} : parse_fit_range(a.fit);
    for (const auto& c : a.cases) plan.cases.push_back(load_case(paths, c));

    const std::optional<Task> against = a.against.empty() ? std::nullopt : std::optional(task_arg(a.against, "--against"));
    if (!a.vert.empty() && (a.frag.empty() || a.tasks.size() != 1))
        throw InputError("VERT FRAG: give both, with exactly one --task (or use --series TASK:VERT:FRAG)");
    std::vector<SeriesSpec> specs;
    for (const auto& t : a.tasks) specs.push_back({task_arg(t, "--task"), std::nullopt, a.vert, a.frag});
    for (const auto& s : a.series) specs.push_back(parse_series(s));
    if (specs.empty()) throw InputError("glint sweep: say what to sweep with --task or --series");
    for (const auto& spec : specs) {
        SweepSeries s;
        s.task = spec.task;
        s.against = spec.against.value_or(against.value_or(spec.task));
        s.label = series_label(spec, s.against);
        for (int n = 2; std::any_of(plan.series.begin(), plan.series.end(), [&](const auto& o) { return o.label == s.label; }); ++n)
            s.label = fmt::format("{} #{}", series_label(spec, s.against), n);
        s.shaders = spec.vert.empty() ? reference_shaders(paths, spec.task)
                                      : ShaderPair{read_shader_file(spec.vert), read_shader_file(spec.frag)};
        plan.series.push_back(std::move(s));
    }
    check_plan(plan);

    const fs::path csv = a.output;
    if (csv.filename().empty()) throw InputError(fmt::format("--output {}: not a file name", a.output));
    fs::path gp = csv, png = csv;
    gp.replace_extension(".gp");
    png.replace_extension(".png");
    if (gp == csv) throw InputError(fmt::format("--output {}: the CSV cannot end in .gp", a.output));

    SweepResult result;
    {
        ProgressBar bar(2);
        const IsolationLimits limits{a.timeout_s, size_t(a.memory_limit_mib * 1024 * 1024)};
        result = run_sweep(plan, !a.no_isolation, limits,
                           [&](size_t done, size_t total, const std::string& what) { bar.update(done, total, what); });
    }

    std::vector<std::string> case_names;
    for (const auto& c : plan.cases) case_names.push_back(c.name);
    std::cout << fmt::format("glint sweep: {} of {}; {} series x {} values; medians of {} timings; {}\n",
                             knob_name(plan.vary.knob), fmt::join(case_names, ", "), plan.series.size(),
                             plan.vary.values.size(), plan.repeat, result.gl_renderer.empty() ? "no GL" : result.gl_renderer);
    print_summary(std::cout, plan, result, fit);
    for (const auto& text : result.rejections) std::cerr << text;

    write_file_atomically(csv, sweep_csv(result.rows));
    std::string written = csv.string();
    if (!a.no_plot) {
        PlotOptions po;
        po.csv_name = csv.filename().string();
        po.png_name = png.filename().string();
        po.metric = *metric;
        po.knob = plan.vary.knob;
        po.repeat = plan.repeat;
        po.fit = fit;
        po.title = !a.title.empty() ? a.title
                                    : fmt::format("glint sweep: {} of {} ({})", knob_name(plan.vary.knob),
                                                  fmt::join(case_names, ", "), result.gl_renderer);
        write_file_atomically(gp, gnuplot_script(result.rows, po));
        written += ", " + gp.string();
        if (const std::string err = run_gnuplot(gp); err.empty())
            written += ", " + png.string();
        else
            std::cerr << fmt::format("glint: warning: no plot: {}; run gnuplot {} to draw it\n", err, gp.string());
    }
    std::cout << "wrote " << written << "\n";
    return result.exit_code();
}

}  // namespace

Verb add_sweep_verb(CLI::App& app) {
    auto args = std::make_shared<SweepArgs>();
    auto* cmd = app.add_subcommand("sweep", "Vary one knob of a case; error against a truth and run time per series, "
                                            "as CSV and a gnuplot plot");
    cmd->add_option("--case", args->cases, "case file, or case name below cases/ (gouraud/sphere-coarse); repeatable")
        ->required()
        ->take_all()->allow_extra_args(false);
    cmd->add_option("--vary", args->vary, "KNOB=V1,V2,... or KNOB=FROM:TO:xFACTOR; KNOB: tessellation, size, shininess, scale")
        ->required();
    cmd->add_option("--task", args->tasks, "a series with the task's reference shaders (or VERT FRAG); repeatable")
        ->take_all()->allow_extra_args(false);
    cmd->add_option("VERT", args->vert, "vertex shader of the single --task's series");
    cmd->add_option("FRAG", args->frag, "fragment shader of the single --task's series");
    cmd->add_option("--series", args->series, "TASK[@AGAINST][:VERT:FRAG], repeatable")->take_all()->allow_extra_args(false);
    cmd->add_option("--against", args->against, "the truth's model for series without @AGAINST (default: their own task)");
    cmd->add_option("--repeat", args->repeat, "timings per point; medians are reported (default 5)")->check(CLI::Range(1, 1000));
    cmd->add_option("--metric", args->metric, "error on the plot's y axis: rmse, max, p99 (default rmse)");
    cmd->add_option("--fit", args->fit, "FROM:TO: only points whose knob value lies in [FROM, TO] enter the slope fits "
                                        "(either side may be empty; default: every point)");
    cmd->add_option("-o,--output", args->output, "the CSV to write; FILE.gp and FILE.png go next to it (default sweep.csv)");
    cmd->add_option("--title", args->title, "the plot's title");
    cmd->add_flag("--no-plot", args->no_plot, "write only the CSV");
    cmd->add_option("--bind", args->binds, "NAME=SEMANTIC or NAME=VALUE for every series' shaders (as in check)")->take_all()->allow_extra_args(false);
    cmd->add_option("--root", args->root, "glint data root holding cases/, shaders/ (default: $GLINT_ROOT, else the source tree)");
    cmd->add_option("--meshes", args->meshes, "directory of OBJ meshes that cases name (default: $GLINT_MESHES)");
    cmd->add_option("--timeout", args->timeout_s, "CPU-time limit in seconds for each point's child process, all its threads together (default 60; wall-clock backstop 2 x this + 30 s)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--memory-limit", args->memory_limit_mib, "address-space limit in MiB per child (default 8192; 0 = none)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--no-isolation", args->no_isolation, "run the GL work in this process (no time or memory limit)");
    cmd->footer(kFooter);
    return {cmd, [args] { return run_sweep_verb(*args); }};
}

}  // namespace glint
