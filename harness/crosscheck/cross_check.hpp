#pragma once
// glint check --cross-check browser: after llvmpipe's run, the same shader pair
// on every compared case in headless Chromium's WebGL 2 (one browser for the
// process, started when the check starts; one page per check, its pair
// compiled once; one DevTools call per case), each image set against llvmpipe's by coverage class. It only
// adds to the report: a per-case agreement, an "implementation-dependent"
// warning where the two differ away from edges, and (with --report) the
// browser's image and the difference map beside glint's. The verdicts stay.
// It compares images the caller holds in memory and returns what it found;
// the caller puts that into the check's report.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "crosscheck/agreement.hpp"
#include "scene/binding.hpp"
#include "shader/glslang_validator.hpp"
#include "shader/shader_source.hpp"
#include "util/image.hpp"

namespace glint {

// One compared case: its file (the scene, the tolerance) and llvmpipe's image of
// it as the canvas shows it, held in memory by the caller.
struct CrossCheckCase {
    const CaseFile* file = nullptr;
    Rgba8Image llvmpipe;
};

struct CrossCheckInput {
    ShaderPair shaders;
    // glslang's answer on `shaders`, got by the caller under the check's limits
    // (run/isolated_validation.hpp: never glslang on a student's text in this
    // process); nullopt with `validation_failure` saying why there is none.
    std::optional<ValidationResult> validation;
    std::string validation_failure;
    // The check's --timeout: the page's load gets it, and each case's draw
    // again, on top of a fixed allowance for Chromium's launch
    // (browser_time_limit_s).
    double timeout_s = 10.0;
    BindOverrides binds;
    std::vector<CrossCheckCase> cases;
    std::filesystem::path mesh_dir;
    bool keep_images = false;  // --report: keep the browser's image and the difference map of a flagged case
};

// What the browser showed for one case, against llvmpipe's image.
struct CaseAgreement {
    std::string name;
    std::optional<BrowserAgreement> agreement;  // nullopt: the browser could not draw the case
    std::string warning;                        // for the case's warnings ("" none)
    Rgba8Image browser, difference;             // keep_images and flagged: browser.png, browser-diff.png
};

struct CrossCheckSummary {
    bool ran = false;
    std::string not_run;  // why the browser did not run (no Chromium, rejected shaders, ...)
    std::string renderer;
    double browser_s = 0.0;            // wall time this cross-check waited for the browser
    double launch_s = 0.0;             // the browser's start, paid once per process and mostly beside the check
    double launch_wait_s = 0.0;        // of browser_s: waiting for that start (0 for a browser already up)
    double load_s = 0.0;               // of browser_s: the page's load (parsing, the compile, the meshes)
    std::string load_parts;            // the page's own account of its load, for the text
    double time_limit_s = 0.0;         // what the browser run was allowed
    std::string chromium_user;         // whom Chromium ran as
    std::string no_sandbox;            // "" when Chromium's sandbox ran; else why not
    std::string page;                  // the self-contained page the browser ran (cross-check.html)
    std::vector<CaseAgreement> cases;  // per compared case, in the input's order
    std::string shader_warning;        // the browser rejects the shaders llvmpipe accepted ("" none)
    std::vector<std::string> notes;    // cases the browser could not draw, and why
    size_t compared() const;
    size_t flagged() const;
};

// The wall time Chromium gets for a page of `cases` cases: a launch allowance
// (a cold start on a loaded machine) plus --timeout for the page's load and
// again per case; a shader that never ends is cut after one. Wall time, not
// CPU time like the check's own: the browser is a dozen processes glint does
// not control, and SwiftShader is slower than llvmpipe, so each case gets what
// the whole pair gets there.
double browser_time_limit_s(double timeout_s, size_t cases);
constexpr double kBrowserLaunchAllowance_s = 60.0;

// Starts the process's browser now, so that its launch overlaps the check's
// own run; a later cross-check uses it. Without Chromium it does nothing.
void start_cross_check_browser();

CrossCheckSummary cross_check_browser(const CrossCheckInput& input);

void write_cross_check_text(std::ostream& out, const CrossCheckSummary& s);

}  // namespace glint
