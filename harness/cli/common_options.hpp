#pragma once
// What the verbs share: the data paths, the output flags, the isolation limits,
// running groups of cases and writing every requested report.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "case/case_file.hpp"
#include "cli/paths.hpp"
#include "isolate/supervisor.hpp"
#include "report/run_report.hpp"
#include "run/suite_runner.hpp"

namespace glint {

inline constexpr int kExitUsage = 3;

struct CommonOptions {
    std::string root, meshes, json, report;
    std::string junit, gradescope;
    double timeout_s = 10.0;
    double memory_limit_mib = 8192;
    bool no_isolation = false;
    int repeat = 1;
    bool estimate_spread = false;  // glint stability: the fp32 spread everywhere, not only where the plain tolerance fails
    std::string images = "all";  // --images: which cases get PNGs in --report

    IsolationLimits limits() const { return {timeout_s, size_t(memory_limit_mib * 1024 * 1024)}; }
};

// --root and --meshes; with `outputs` also --json, --report, --junit, --gradescope, --timeout, --memory-limit, --no-isolation.
void add_common_options(CLI::App* app, CommonOptions& o, bool outputs);

// What a run of cases needs from the flags: meshes, references, --report's images, --repeat.
RunOptions run_options(const CommonOptions& o, const DataPaths& paths, bool check_references);

// Every output location is tried before anything renders (OutputError
// otherwise): a read-only or full report directory is an output error, never a
// CRASH or FAIL of the shader. Marks --report INCOMPLETE until finish() is done.
void check_outputs(const CommonOptions& o);

// check_outputs, then runs the groups (isolated unless --no-isolation), PNGs into --report as cases finish.
RunReport run_groups(const std::vector<SuiteGroup>& groups, const CommonOptions& o, const DataPaths& paths,
                     bool check_references);

// Writes --json, --junit, --gradescope and --report (then drops the report
// directory's INCOMPLETE marker); OutputError when any write fails.
void write_outputs(const RunReport& report, const CommonOptions& o, std::ostream& out);

// Prints the text report and writes the outputs; returns the exit code.
int finish(const RunReport& report, const CommonOptions& o);
int finish(const RunReport& report, const CommonOptions& o, std::ostream& out, bool colour);

// The task's reference solution, shaders/<task>.vert and .frag.
ShaderPair reference_shaders(const DataPaths& paths, Task task);

// One group per task: its reference shaders and its cases (which must outlive the groups).
std::vector<SuiteGroup> reference_groups(const DataPaths& paths, const std::vector<CaseFile>& cases);

// Case files and directories from the command line; every case when empty.
std::vector<CaseFile> cases_from_args(const DataPaths& paths, const std::vector<std::string>& files);

// A verb: its CLI11 subcommand and what runs when it was chosen.
struct Verb {
    CLI::App* command = nullptr;
    std::function<int()> run;
};

}  // namespace glint
