#pragma once
// glint sweep: one knob of a case varied over a list of values; at each value
// every series' shader pair is rendered on the GL path and its image measured
// against a truth computed by the CPU reference, with the run time of both.
//
// A series is a shader pair of a task and the model it is measured against.
// The truth is that model evaluated per fragment where its task evaluates per
// vertex: for Gouraud that is the Phong model per fragment, so a Gouraud
// series measures exactly the error of the per-vertex approximation. Truth
// and render share the geometry (the same tessellated mesh at each point), so
// the error is the shading's alone.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "case/case_file.hpp"
#include "outcome/exit_code.hpp"
#include "isolate/supervisor.hpp"
#include "reference/formulation.hpp"
#include "scene/binding.hpp"
#include "shader/shader_source.hpp"
#include "sweep/knob.hpp"

namespace glint {

// `TASK[@AGAINST][:VERT:FRAG]`, e.g. "gouraud", "gouraud@blinn-phong",
// "phong:my.vert:my.frag". Throws InputError on a malformed spec or an unknown task.
struct SeriesSpec {
    Task task = Task::phong;
    std::optional<Task> against;  // unset: the --against default
    std::string vert, frag;       // empty: the task's reference shaders
};
SeriesSpec parse_series(std::string_view spec);

struct SweepSeries {
    std::string label;   // "gouraud vs phong"; no commas or quotes (it is a CSV field and a gnuplot string)
    Task task = Task::phong;
    Task against = Task::phong;
    ShaderPair shaders;
};

// The label glint gives a series: the task, or the vertex shader's stem when
// the pair is the user's, then " vs " and the truth's task ("per-fragment
// gouraud" for Gouraud's).
std::string series_label(const SeriesSpec& spec, Task against);

// The truth's scene and formulation for a series measured against `against`.
Scene truth_scene(const Scene& scene, Task against);
Formulation truth_formulation(Task against);

struct SweepPlan {
    std::vector<CaseFile> cases;   // one curve per case and series
    std::vector<SweepSeries> series;
    KnobSweep vary;
    int repeat = 5;                // timings per point; the medians are reported
    BindOverrides binds;
    std::filesystem::path mesh_dir;
};

// Throws InputError when a series or its truth needs a parameter the case does
// not define (a Phong series on a Lambert case), or the knob does not apply.
void check_plan(const SweepPlan& plan);

enum class PointStatus { ok, error, timed_out, crashed, rejected, not_run };
std::string_view point_status_name(PointStatus s);  // "ok", "error", "timeout", "crash", "rejected", "not run"

struct SweepRow {
    std::string series;      // the series' label
    std::string case_name;   // "gouraud/sphere-coarse"
    std::string curve;       // what plots and tables call the curve: the series, after the case's stem when there are several cases
    size_t series_index = 0, case_index = 0;
    Task task = Task::phong;
    Task against = Task::phong;
    Knob knob = Knob::tessellation;
    double value = 0.0;
    size_t vertices = 0, triangles = 0;
    int width = 0, height = 0;
    double rmse = 0.0, max = 0.0, p99 = 0.0;  // LSB (1/255) against the truth
    double failing_fraction = 0.0;            // pixels beyond the case's tolerance
    double gl_ms = 0.0;                       // GL render + readback, median of `repeat`
    double reference_ms = 0.0;                // the truth: rasterise + shade, median of `repeat`
    PointStatus status = PointStatus::ok;
    std::string message;                      // why a point is not ok
};

struct SweepResult {
    std::vector<SweepRow> rows;                // case-major, then series, then value
    std::vector<std::string> rejections;       // one block of diagnostics per rejected series
    std::string gl_renderer;                   // "llvmpipe (LLVM 15.0.6, 256 bits)"
    ExitCode exit_code() const;                // pass all ok, rejected a series rejected, fail another point not ok
};

// Called before each point with (points done, points in all, what runs now).
using SweepProgress = std::function<void(size_t done, size_t total, const std::string& what)>;

// Each point runs in its own child process under `limits` (unless `isolate` is
// false): a hang or a crash becomes that point's status, and the rest of its
// series is not run. Input errors in a child come back as InputError.
SweepResult run_sweep(const SweepPlan& plan, bool isolate, const IsolationLimits& limits,
                      const SweepProgress& progress = {});

}  // namespace glint
