// The sweep's pure parts: --vary and --series parsing, applying a knob to a
// case, the log-log slope, the CSV layout. No GL.
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/knob.hpp"
#include "sweep/progress_bar.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_output.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

TEST(ParseVary, List) {
    const KnobSweep k = parse_vary("tessellation=24,6,12");
    EXPECT_EQ(k.knob, Knob::tessellation);
    EXPECT_EQ(k.values, (std::vector<double>{6, 12, 24}));  // sorted
    EXPECT_EQ(parse_vary("shininess=8, 16.5 ,64").values, (std::vector<double>{8, 16.5, 64}));
    EXPECT_EQ(parse_vary("size=128").values, (std::vector<double>{128}));
    EXPECT_EQ(parse_vary("scale=0.5,2").knob, Knob::scale);
}

TEST(ParseVary, Aliases) {
    EXPECT_EQ(parse_vary("segments=8").knob, Knob::tessellation);
    EXPECT_EQ(parse_vary("subdivisions=8").knob, Knob::tessellation);
    EXPECT_EQ(parse_vary("image-size=64").knob, Knob::image_size);
}

TEST(ParseVary, GeometricProgression) {
    EXPECT_EQ(parse_vary("tessellation=6:96:x2").values, (std::vector<double>{6, 12, 24, 48, 96}));
    EXPECT_EQ(parse_vary("size=64:1000:x2").values, (std::vector<double>{64, 128, 256, 512}));  // up to TO
    EXPECT_EQ(parse_vary("shininess=1:100:x10").values, (std::vector<double>{1, 10, 100}));
    // Integer knobs round each value; values that round alike count once.
    EXPECT_EQ(parse_vary("tessellation=4:9:x1.1").values, (std::vector<double>{4, 5, 6, 7, 8, 9}));
    const auto s = parse_vary("scale=0.5:2:x1.4142135623730951").values;
    ASSERT_EQ(s.size(), 5u);
    EXPECT_NEAR(s[4], 2.0, 1e-9);
    EXPECT_EQ(parse_vary("size=32:32:x2").values, (std::vector<double>{32}));
}

TEST(ParseVary, BadInputIsInputError) {
    for (const char* bad : {"tessellation", "=6,12", "colour=1,2", "tessellation=", "tessellation=6,,12",
                            "tessellation=6,twelve", "tessellation=6.5", "tessellation=6,6", "size=0", "size=5000",
                            "shininess=-1", "scale=0", "tessellation=96:6:x2", "tessellation=6:96:x1",
                            "tessellation=6:96:2", "tessellation=6:96", "tessellation=6:96:x2:1", "tessellation=6:96:xtwo",
                            "shininess=nan", "shininess=inf", "size=1:4096:x1.0001"}) {
        EXPECT_THROW(parse_vary(bad), InputError) << bad;
    }
}

TEST(ParseVary, MessagesSayWhatIsWrong) {
    try {
        parse_vary("colour=1");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown knob"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("tessellation, size, shininess, scale"), std::string::npos) << e.what();
    }
    try {
        parse_vary("tessellation=6:96:2");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("xFACTOR"), std::string::npos) << e.what();
    }
}

CaseFile sphere_case() {
    CaseFile c;
    c.name = "gouraud/test";
    c.task = Task::gouraud;
    c.scene.task = Task::gouraud;
    c.scene.material.shininess = 32.0;
    return c;
}

TEST(ApplyKnob, Tessellation) {
    CaseFile c = sphere_case();
    CaseFile s = apply_knob(c, Knob::tessellation, 24);
    EXPECT_EQ(s.mesh.segments, 24);
    EXPECT_EQ(s.mesh.rings, 12);
    c.mesh.kind = MeshKind::torus;
    s = apply_knob(c, Knob::tessellation, 40);
    EXPECT_EQ(s.mesh.segments, 40);
    EXPECT_EQ(s.mesh.sides, 20);
    c.mesh.kind = MeshKind::plane;
    EXPECT_EQ(apply_knob(c, Knob::tessellation, 7).mesh.subdivisions, 7);
    c.mesh.kind = MeshKind::sphere;
    EXPECT_THROW(apply_knob(c, Knob::tessellation, 3), InputError);
    c.mesh.kind = MeshKind::torus;
    EXPECT_THROW(apply_knob(c, Knob::tessellation, 5), InputError);
    c.mesh.kind = MeshKind::obj;
    c.mesh.file = "teapot.obj";
    EXPECT_THROW(apply_knob(c, Knob::tessellation, 8), InputError);
}

TEST(ApplyKnob, SizeShininessScale) {
    const CaseFile c = sphere_case();
    const CaseFile s = apply_knob(c, Knob::image_size, 300);
    EXPECT_EQ(s.scene.width, 300);
    EXPECT_EQ(s.scene.height, 300);
    EXPECT_EQ(*apply_knob(c, Knob::shininess, 7.5).scene.material.shininess, 7.5);
    EXPECT_EQ(apply_knob(c, Knob::scale, 0.5).scene.model.scale, glm::dvec3(0.5));
    CaseFile lambert = c;
    lambert.task = Task::lambert;
    lambert.scene.material.shininess.reset();
    EXPECT_THROW(apply_knob(lambert, Knob::shininess, 8), InputError);
}

TEST(ParseSeries, Forms) {
    SeriesSpec s = parse_series("gouraud");
    EXPECT_EQ(s.task, Task::gouraud);
    EXPECT_FALSE(s.against);
    EXPECT_TRUE(s.vert.empty());
    s = parse_series("gouraud@blinn-phong");
    EXPECT_EQ(s.against, Task::blinn_phong);
    s = parse_series("phong:dir/my.vert:dir/my.frag");
    EXPECT_EQ(s.task, Task::phong);
    EXPECT_EQ(s.vert, "dir/my.vert");
    EXPECT_EQ(s.frag, "dir/my.frag");
    EXPECT_EQ(series_label(s, Task::phong), "my vs phong");
    EXPECT_EQ(series_label(parse_series("gouraud"), Task::phong), "gouraud vs phong");
    EXPECT_EQ(series_label(parse_series("gouraud"), Task::gouraud), "gouraud vs per-fragment gouraud");
    for (const char* bad : {"toon", "gouraud@toon", "phong:only.vert", "phong:a:b:c", "phong::b", "phong:a:", ""})
        EXPECT_THROW(parse_series(bad), InputError) << bad;
}

TEST(Truth, GouraudTruthIsPerFragment) {
    EXPECT_EQ(truth_formulation(Task::gouraud).geometry.stage, EvaluationStage::per_fragment);
    EXPECT_FALSE(truth_formulation(Task::phong).geometry.stage);
    EXPECT_FALSE(truth_formulation(Task::flat).geometry.stage);  // flat's model is per face
    Scene scene;
    scene.task = Task::gouraud;
    EXPECT_EQ(truth_scene(scene, Task::blinn_phong).task, Task::blinn_phong);
}

TEST(Slope, LeastSquaresOnLogLog) {
    const std::vector<double> x{1, 2, 4, 8, 16};
    std::vector<double> y;
    for (double v : x) y.push_back(3.0 / v);
    EXPECT_NEAR(*loglog_slope(x, y), -1.0, 1e-12);
    y.clear();
    for (double v : x) y.push_back(0.5 * v * v);
    EXPECT_NEAR(*loglog_slope(x, y), 2.0, 1e-12);
    // Non-positive points are left out; one point or one x gives no slope.
    EXPECT_NEAR(*loglog_slope({1, 2, 0, 4}, {1, 0.5, 7, 0.25}), -1.0, 1e-12);
    EXPECT_FALSE(loglog_slope({1}, {1}));
    EXPECT_FALSE(loglog_slope({2, 2}, {1, 3}));
    EXPECT_EQ(slope_text(-1.0 / 3.0), "-0.33");
    EXPECT_EQ(slope_text(0.004), "0.00");
    EXPECT_EQ(slope_text(-0.001), "0.00");
    EXPECT_EQ(slope_text(std::nullopt), "n/a");
    // Noisy: the least-squares value, not the end points'.
    EXPECT_NEAR(*loglog_slope({1, std::exp(1.0), std::exp(2.0)}, {1, std::exp(-1.0), std::exp(-1.5)}), -0.75, 1e-12);
}

TEST(FitRange, Parse) {
    EXPECT_TRUE(parse_fit_range("16:128").contains(16));
    EXPECT_TRUE(parse_fit_range("16:128").contains(128));
    EXPECT_FALSE(parse_fit_range("16:128").contains(129));
    EXPECT_TRUE(parse_fit_range(":128").contains(1));
    EXPECT_TRUE(parse_fit_range("16:").contains(1e9));
    for (const char* bad : {"16", "128:16", "a:b", "1:2:3"}) EXPECT_THROW(parse_fit_range(bad), InputError) << bad;
}

SweepRow point(const std::string& case_name, double v) {
    SweepRow r;
    r.series = "a";
    r.case_name = case_name;
    r.value = v;
    r.vertices = size_t(v * v);
    r.rmse = v == 8.0 ? 1.0 : 100.0 / (v * v);  // 8 is off the line
    r.gl_ms = v;
    return r;
}

TEST(Slopes, PerCurveWithinTheFitRange) {
    std::vector<SweepRow> rows;
    for (double v : {8.0, 16.0, 32.0, 64.0}) rows.push_back(point("c", v));
    rows.push_back(point("d", 8.0));  // another curve
    const auto all = fit_slopes(rows);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].points, 4u);
    EXPECT_GT(*all[0].vs_measure[0], -1.0);
    const auto fitted = fit_slopes(rows, parse_fit_range("16:"));
    EXPECT_EQ(fitted[0].points, 3u);
    EXPECT_NEAR(*fitted[0].vs_measure[0], -1.0, 1e-12);  // rmse ~ vertices^-1
    EXPECT_NEAR(*fitted[0].vs_gl[0], -2.0, 1e-12);       // ~ gl_ms^-2
    EXPECT_NEAR(*fitted[0].gl_vs_measure, 0.5, 1e-12);   // gl_ms ~ vertices^0.5
    EXPECT_EQ(fitted[1].points, 0u);
    EXPECT_FALSE(fitted[1].vs_measure[0]);
}

TEST(Csv, ColumnsAndRows) {
    SweepRow r;
    r.series = "gouraud vs phong";
    r.case_name = "gouraud/sphere-coarse";
    r.task = Task::gouraud;
    r.value = 12;
    r.vertices = 91;
    r.triangles = 132;
    r.width = r.height = 128;
    r.rmse = 1.5;
    r.gl_ms = 2.25;
    SweepRow failed = r;
    failed.status = PointStatus::timed_out;
    failed.message = "timed out after 1.0 s, really";
    const std::string csv = sweep_csv({r, failed});
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "series,knob,value,vertices,triangles,width,height,rmse_lsb,max_lsb,p99_lsb,failing_fraction,gl_ms,"
              "reference_ms,case,task,against,status,message");
    EXPECT_NE(csv.find("gouraud vs phong,tessellation,12,91,132,128,128,1.5,0,0,0,2.25,0,gouraud/sphere-coarse,gouraud,phong,ok,\n"),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find(",128,128,,,,,,,gouraud/sphere-coarse,gouraud,phong,timeout,timed out after 1.0 s; really\n"),
              std::string::npos)
        << csv;
}

TEST(Plot, ScriptReadsTheCsvAndEscapesLabels) {
    std::vector<SweepRow> rows{point("gouraud/sphere-coarse", 16.0), point("gouraud/sphere-coarse", 32.0)};
    for (auto& r : rows) {
        r.series = "my_shader vs phong";
        r.curve = r.series;
    }
    PlotOptions o;
    o.csv_name = "out.csv";
    o.png_name = "out.png";
    o.title = "a \"title\"";
    o.metric = SweepMetric::max;
    o.fit = parse_fit_range("16:");
    const std::string s = gnuplot_script(rows, o);
    EXPECT_NE(s.find("csv = \"out.csv\""), std::string::npos);
    EXPECT_NE(s.find("set output \"out.png\""), std::string::npos);
    EXPECT_NE(s.find("pngcairo"), std::string::npos);
    EXPECT_NE(s.find("set terminal png "), std::string::npos);  // the fallback without cairo
    EXPECT_NE(s.find("set logscale xy"), std::string::npos);
    EXPECT_NE(s.find("\"a \\\"title\\\"\""), std::string::npos) << s;           // quoted for gnuplot
    EXPECT_NE(s.find("strcol(1) eq \"my_shader vs phong\""), std::string::npos);  // the CSV's own text
    EXPECT_NE(s.find("my\\\\_shader vs phong:"), std::string::npos) << s;        // no subscript in the key
    EXPECT_NE(s.find("$9"), std::string::npos);                                    // max_lsb
    EXPECT_NE(s.find("mesh vertices V"), std::string::npos);
    EXPECT_NE(s.find("over tessellation 16.."), std::string::npos);
    EXPECT_NE(s.find("with labels"), std::string::npos);                           // points labelled
}

TEST(Progress, LineShowsCounts) {
    EXPECT_EQ(progress_line(0, 4, "a"), "[------------------------] 0/4  a");
    EXPECT_EQ(progress_line(2, 4, ""), "[############------------] 2/4");
    EXPECT_EQ(progress_line(4, 4, "x", 10).size(), 10u);
}

}  // namespace
}  // namespace glint
