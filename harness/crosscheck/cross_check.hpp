#pragma once
// glint check --cross-check browser: after llvmpipe's run, the same shader pair
// on every compared case in headless Chromium's WebGL 2 (one launch for the
// whole check), each image set against llvmpipe's by coverage class. It only
// adds to the report: a per-case agreement, an "implementation-dependent"
// warning where the two differ away from edges, and (with --report) the
// browser's image and the difference map beside glint's. The verdicts stay.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "crosscheck/agreement.hpp"
#include "report/run_report.hpp"
#include "scene/binding.hpp"
#include "shader/shader_source.hpp"

namespace glint {

struct CrossCheckInput {
    ShaderPair shaders;
    BindOverrides binds;
    std::vector<const CaseFile*> cases;   // what the check ran (found by name in the report)
    std::filesystem::path mesh_dir;
    std::filesystem::path images_dir;     // where the check wrote each case's result.png
    std::filesystem::path report_dir;     // --report: browser.png, browser-diff.png and the page go here ("" none)
};

struct CrossCheckSummary {
    bool ran = false;
    std::string not_run;                  // why the browser did not run (no Chromium, rejected shaders, ...)
    std::string renderer;
    double browser_s = 0.0;
    std::vector<std::pair<std::string, BrowserAgreement>> rows;  // per compared case
    std::vector<std::string> notes;       // cases the browser could not draw, and why
    size_t flagged() const;
};

// Fills CaseOutcome::cross_check and the warnings of `report`'s cases.
CrossCheckSummary cross_check_browser(RunReport& report, const CrossCheckInput& input);

void write_cross_check_text(std::ostream& out, const CrossCheckSummary& s);

}  // namespace glint
