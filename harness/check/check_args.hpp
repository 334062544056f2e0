#pragma once
// The arguments of a check, in one grammar shared by `glint check`, an entry
// of `glint batch` and a graded submission (glint grade turns a submission
// into them, for a worker or for a `glint check` process alike), and the
// output and isolation options every verb that runs cases shares.
#include <stdexcept>
#include <string>
#include <vector>


#include "isolate/supervisor.hpp"

namespace CLI {
class App;  // CLI11's: only the .cpp files that define options include it (it is heavy to compile)
}

namespace glint {

struct CommonOptions {
    std::string root, meshes, json, report;
    std::string junit, gradescope;
    std::string config;  // --config: the course file --gradescope scores by
    double timeout_s = 10.0;
    double memory_limit_mib = 8192;
    bool no_isolation = false;
    bool verbose = false;  // --verbose: the text report's every figure (today's detail), not only the student's answer
    int repeat = 1;
    bool estimate_spread = false;  // glint stability: the fp32 spread everywhere, not only where the plain tolerance fails
    std::string images = "all";  // --images: which cases get PNGs in --report

    IsolationLimits limits() const { return {timeout_s, size_t(memory_limit_mib * 1024 * 1024)}; }
};

// --timeout (CPU seconds) and --memory-limit (MiB), for `what` ("each shader pair's child process").
void add_limit_options(CLI::App* app, double& timeout_s, double& memory_limit_mib, const std::string& what);

// --root and --meshes; with `outputs` also --json, --report, --junit, --gradescope, --timeout, --memory-limit, --no-isolation.
void add_common_options(CLI::App* app, CommonOptions& o, bool outputs);

struct CheckArgs {
    CommonOptions common;
    std::string task, vert, frag, project, assets, submission, cross_check;
    std::string precision = "browser", convention = "shaderlab", zero_init = "browser", sanitizer = "on";
    std::vector<std::string> binds, params;
    bool no_fix = false;     // --no-fix: no repair search after a failing check
    std::string fix_out;     // --fix-out DIR: the repaired pair, with the student's file names
    // --fix-budget: case renders the repair search makes at most; kDefaultFixRenders
    // (repair_search.hpp), repeated so that this light header need not include the search.
    size_t fix_budget = 150;  // NOLINT(readability-magic-numbers): kDefaultFixRenders, see above
    // --fix-wall-cap (hidden, for tests): the search's wall-time cap in seconds in
    // place of --timeout's, so a test can drive the time-cap path deterministically; 0: --timeout's.
    double fix_wall_cap_s = 0.0;
};

// check's options and positional arguments.
void add_check_options(CLI::App* cmd, CheckArgs& args);

// What is wrong with a list of check's arguments (a batch entry's), in CLI11's words or ours.
struct CheckUsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parses check's arguments as they come after `glint check`. Throws
// CheckUsageError, naming an option check does not have before CLI11 would
// complain that --task is missing.
CheckArgs parse_check_arguments(const std::vector<std::string>& args);

}  // namespace glint
