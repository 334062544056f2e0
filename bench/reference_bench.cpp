// The CPU reference's stages per case, in one process and without GL:
// rasterising the scene, shading the reference formulation over the
// rasterisation (in fp64, and in fp32 for scale: shade32), both together
// (what a passing case's reference costs), and the plain comparison with an
// image equal to the reference. Every case of a
// task at 128², 256² and 512²; the reference's stages on one thread and on two
// (threads:N), as glint gives them when it judges one case at a time.
//
//   build/release/bench/glint_reference_bench [--task phong] [--meshes DIR] [google-benchmark flags]
//
// bench/run.sh runs it beside the whole-process bench (docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "compare/image_compare.hpp"
#include "compare/student_image.hpp"
#include "mesh/mesh_spec.hpp"
#include "reference/formulation.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/shading_samples.hpp"
#include "scene/task.hpp"
#include "util/allocator_tuning.hpp"
#include "util/parallel.hpp"
#include "util/unorm8.hpp"

namespace {

// A deviation of the fp32 shading counted as more than rounding noise, in shown LSB.
constexpr double kSmallLsb = 1e-3;

struct Options {
    std::string task = "phong";
    std::filesystem::path root = GLINT_BENCH_DATA_DIR;
    std::filesystem::path meshes = std::filesystem::path(GLINT_BENCH_DATA_DIR) / "../shared/meshes";
};

// Our own flags, taken out of argv before Google Benchmark reads the rest.
Options take_options(int& argc, char** argv) {
    Options o;
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--task" || a == "--meshes" || a == "--root") && i + 1 < argc) {
            const std::string v = argv[++i];
            if (a == "--task") o.task = v;
            else if (a == "--meshes") o.meshes = v;
            else o.root = v;
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    return o;
}

glint::Scene scene_of(const glint::CaseFile& c, const std::filesystem::path& meshes, int size) {
    glint::Scene s = c.scene;
    s.mesh = glint::build_mesh(c.mesh, meshes);
    s.width = s.height = size;
    return s;
}

void register_case(const glint::CaseFile& c, const glint::Scene& scene) {
    const std::string suffix = "/" + c.name + "/" + std::to_string(scene.width);
    const double margin = c.tolerance.coverage_margin;
    const glint::Formulation reference;
    benchmark::RegisterBenchmark(("rasterise" + suffix).c_str(), [=](benchmark::State& st) {
        const glint::ParallelScope threads(unsigned(st.range(0)));
        for (auto _ : st) benchmark::DoNotOptimize(glint::rasterise_scene(scene, margin));
    })->Unit(benchmark::kMillisecond)->ArgName("threads")->Arg(1)->Arg(2);
    benchmark::RegisterBenchmark(("shade" + suffix).c_str(), [=](benchmark::State& st) {
        const glint::ParallelScope threads(unsigned(st.range(0)));
        const auto raster = glint::rasterise_scene(scene, margin);
        for (auto _ : st) benchmark::DoNotOptimize(glint::shade_reference(scene, raster, reference));
    })->Unit(benchmark::kMillisecond)->ArgName("threads")->Arg(1)->Arg(2);
    // The same shading in fp32 (ShadingSamples<float>, the term functions the
    // conditioning estimate runs): the most an fp32 shading path could save
    // before any fp64 re-evaluation. Not what glint judges by (docs/performance.md).
    benchmark::RegisterBenchmark(("shade32" + suffix).c_str(), [=](benchmark::State& st) {
        const glint::ParallelScope threads(unsigned(st.range(0)));
        const auto raster = glint::rasterise_scene(scene, margin);
        for (auto _ : st) {
            const glint::ShadingSamples<float> samples(scene, *raster, reference);
            benchmark::DoNotOptimize(samples.shade(reference.composition));
        }
        // How far the fp32 colours land from fp64's (shown LSB, worst channel): the
        // error bound an fp32 path would have to prove, and how often it is met.
        const auto fp32 = glint::ShadingSamples<float>(scene, *raster, reference).shade(reference.composition);
        const glint::ReferenceImage fp64 = glint::shade_reference(scene, raster, reference);
        double worst = 0.0, above = 0.0;
        for (size_t i = 0; i < fp32.colour.size(); ++i) {
            double d = 0.0;
            for (int ch = 0; ch < 3; ++ch)
                d = std::max(d, std::abs(glint::on_screen(double(fp32.colour[i][ch])) - glint::on_screen(fp64.candidate_colour[i][ch])));
            worst = std::max(worst, d);
            above += d > kSmallLsb ? 1.0 : 0.0;
        }
        st.counters["fp32_max_lsb"] = worst;
        st.counters["fp32_share_over_1e-3_lsb"] = fp32.colour.empty() ? 0.0 : above / double(fp32.colour.size());
    })->Unit(benchmark::kMillisecond)->ArgName("threads")->Arg(1)->Arg(2);
    benchmark::RegisterBenchmark(("reference" + suffix).c_str(), [=](benchmark::State& st) {
        const glint::ParallelScope threads(unsigned(st.range(0)));
        for (auto _ : st) benchmark::DoNotOptimize(glint::render_reference(scene, reference, margin));
    })->Unit(benchmark::kMillisecond)->ArgName("threads")->Arg(1)->Arg(2);
    benchmark::RegisterBenchmark(("compare" + suffix).c_str(), [=](benchmark::State& st) {
        const glint::ReferenceImage ref = glint::render_reference(scene, reference, margin);
        glint::FloatImage raw(ref.width(), ref.height());
        const glint::DoubleImage exact = glint::exact_image(ref);
        for (size_t p = 0; p < raw.size(); ++p) raw.pixels[p] = glm::vec4(exact.pixels[p]);
        const glint::StudentImage student = glint::student_image(std::move(raw), {});
        for (auto _ : st) benchmark::DoNotOptimize(glint::compare_images(student, ref, c.tolerance));
    })->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
    glint::keep_freed_memory();  // as glint itself runs
    const Options o = take_options(argc, argv);
    std::vector<glint::Scene> scenes;
    for (const glint::CaseFile& c : glint::load_cases(o.root / "cases" / o.task, o.root / "cases"))
        for (int size : {128, 256, 512}) register_case(c, scene_of(c, o.meshes, size));
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
