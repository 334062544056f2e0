// A small sweep end to end, through the isolated child processes glint uses:
// Gouraud against per-fragment Phong on a coarse and a finer sphere, the CSV
// it writes and the plot gnuplot draws from it; a shader that hangs (or crashes) ends its curve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "case/case_file.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_output.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "../unit/test_support.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = GLINT_SOURCE_DIR;

SweepSeries series(Task task, Task against, const fs::path& vert, const fs::path& frag) {
    SweepSeries s;
    s.task = task;
    s.against = against;
    s.label = series_label({task, against, vert.string(), frag.string()}, against);
    s.shaders = {read_shader_file(vert.string()), read_shader_file(frag.string())};
    return s;
}

SweepSeries reference_series(Task task, Task against) {
    const std::string stem = (kRoot / "shaders" / std::string(task_info(task).name)).string();
    SweepSeries s = series(task, against, stem + ".vert", stem + ".frag");
    s.label = series_label({task, against, "", ""}, against);
    return s;
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

TEST(SweepEndToEnd, GouraudErrorAgainstPhongFallsWithTessellation) {
    SweepPlan plan;
    plan.cases.push_back(parse_case_file(kRoot / "cases/gouraud/sphere-coarse.toml", kRoot / "cases"));
    plan.series.push_back(reference_series(Task::gouraud, Task::phong));
    plan.series.push_back(reference_series(Task::phong, Task::phong));
    plan.vary = parse_vary("tessellation=8,48");
    plan.repeat = 2;
    size_t calls = 0, last_total = 0;
    const SweepResult r = run_sweep(plan, true, {60.0, size_t(8) << 30}, [&](size_t done, size_t total, const std::string&) {
        EXPECT_EQ(done, calls);
        ++calls;
        last_total = total;
    });
    EXPECT_EQ(calls, 5u);  // before each of the 4 points, and once at the end
    EXPECT_EQ(last_total, 4u);
    EXPECT_EQ(r.exit_code(), ExitCode::pass);
    ASSERT_EQ(r.rows.size(), 4u);
    EXPECT_NE(r.gl_renderer.find("llvmpipe"), std::string::npos) << r.gl_renderer;
    for (const auto& row : r.rows) {
        EXPECT_EQ(row.status, PointStatus::ok) << row.message;
        EXPECT_GT(row.gl_ms, 0.0);
        EXPECT_GT(row.reference_ms, 0.0);
        EXPECT_EQ(row.width, 128);
    }
    const SweepRow &coarse = r.rows[0], &fine = r.rows[1];
    EXPECT_EQ(coarse.series, "gouraud vs phong");
    EXPECT_EQ(coarse.vertices, 9u * 5u);  // (segments + 1) x (rings + 1), rings = segments / 2
    EXPECT_EQ(fine.vertices, 49u * 25u);
    EXPECT_LT(coarse.triangles, fine.triangles);
    // The per-vertex approximation's error falls as the mesh is refined...
    EXPECT_GT(coarse.rmse, 2.0 * fine.rmse);
    EXPECT_GT(coarse.max, fine.max);
    EXPECT_GT(coarse.max, 10.0);  // the coarse sphere misses the highlight by far
    // ...while the per-fragment shader matches its truth at any tessellation.
    EXPECT_EQ(r.rows[2].series, "phong vs phong");
    EXPECT_LT(r.rows[2].rmse, 0.5);
    EXPECT_LT(r.rows[3].rmse, 0.5);
    EXPECT_LT(r.rows[2].rmse, fine.rmse);

    const auto slopes = fit_slopes(r.rows);
    ASSERT_EQ(slopes.size(), 2u);
    EXPECT_LT(*slopes[0].vs_measure[int(SweepMetric::rmse)], -0.3);

    // The CSV: the documented columns, one line per point.
    test::ScratchDir dir;
    const fs::path csv = dir.path() / "sweep.csv";
    write_file_atomically(csv, sweep_csv(r.rows));
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    const std::vector<std::string> columns = split(header);
    EXPECT_EQ(columns, sweep_csv_columns());
    for (const char* c : {"series", "knob", "value", "vertices", "triangles", "width", "height", "rmse_lsb", "max_lsb",
                          "p99_lsb", "failing_fraction", "gl_ms", "reference_ms"})
        EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
    std::vector<std::vector<std::string>> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(split(line));
    ASSERT_EQ(lines.size(), 4u);
    for (const auto& l : lines) ASSERT_EQ(l.size(), columns.size());
    EXPECT_EQ(lines[0][0], "gouraud vs phong");
    EXPECT_EQ(lines[0][1], "tessellation");
    EXPECT_EQ(lines[0][2], "8");
    EXPECT_EQ(lines[1][2], "48");
    EXPECT_GT(std::stod(lines[0][7]), std::stod(lines[1][7]));  // rmse_lsb falls

    // The plot: a script next to the CSV, drawn by gnuplot.
    PlotOptions po;
    po.csv_name = "sweep.csv";
    po.png_name = "sweep.png";
    po.title = "test";
    po.repeat = plan.repeat;
    const std::string script = gnuplot_script(r.rows, po);
    EXPECT_NE(script.find("set logscale xy"), std::string::npos);
    EXPECT_NE(script.find("GL render + readback t [ms"), std::string::npos);
    EXPECT_NE(script.find("[LSB = 1/255]"), std::string::npos);
    write_file_atomically(dir.path() / "sweep.gp", script);
    EXPECT_EQ(run_gnuplot(dir.path() / "sweep.gp"), "");
    ASSERT_TRUE(fs::exists(dir.path() / "sweep.png"));
    EXPECT_GT(fs::file_size(dir.path() / "sweep.png"), 10000u);
}

TEST(SweepEndToEnd, HostileShaderEndsItsCurve) {
    const fs::path hostile = kRoot / "tests/corpus/lambert/hostile/gigantic-local-array";
    SweepPlan plan;
    plan.cases.push_back(parse_case_file(kRoot / "cases/lambert/sphere-point.toml", kRoot / "cases"));
    plan.series.push_back(series(Task::lambert, Task::lambert, hostile / "shader.vert", hostile / "shader.frag"));
    plan.series.push_back(reference_series(Task::lambert, Task::lambert));
    plan.vary = parse_vary("size=16,32");
    plan.repeat = 1;
    const SweepResult r = run_sweep(plan, true, {6.0, size_t(8) << 30});  // the reference series must finish under a loaded ctest -j2
    ASSERT_EQ(r.rows.size(), 4u);
    EXPECT_TRUE(r.rows[0].status == PointStatus::timed_out || r.rows[0].status == PointStatus::crashed)
        << point_status_name(r.rows[0].status) << ": " << r.rows[0].message;
    EXPECT_EQ(r.rows[1].status, PointStatus::not_run);
    EXPECT_EQ(r.rows[1].width, 32);  // geometry of a point not run is still reported
    EXPECT_EQ(r.rows[1].vertices, 49u * 25u);
    EXPECT_EQ(r.rows[2].status, PointStatus::ok) << r.rows[2].message;  // the other series goes on
    EXPECT_EQ(r.rows[3].status, PointStatus::ok) << r.rows[3].message;
    EXPECT_EQ(r.exit_code(), ExitCode::fail);
}

TEST(SweepEndToEnd, PlanErrorsAreInputErrors) {
    SweepPlan plan;
    plan.cases.push_back(parse_case_file(kRoot / "cases/lambert/sphere-point.toml", kRoot / "cases"));
    plan.series.push_back(reference_series(Task::phong, Task::phong));  // a Lambert case has no ks
    plan.vary = parse_vary("size=16");
    EXPECT_THROW(check_plan(plan), InputError);
    plan.series = {reference_series(Task::lambert, Task::lambert)};
    plan.vary = parse_vary("shininess=8");
    EXPECT_THROW(check_plan(plan), InputError);
    plan.vary = parse_vary("size=16");
    plan.repeat = 0;
    EXPECT_THROW(check_plan(plan), InputError);
}

}  // namespace
}  // namespace glint
