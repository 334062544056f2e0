#pragma once
// What the verbs that run cases share: the run's options from the flags,
// running groups of cases (isolated or not), and writing every requested report.
#include <iosfwd>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "check/check_args.hpp"
#include "check/data_paths.hpp"
#include "outcome/exit_code.hpp"
#include "outcome/run_report.hpp"
#include "run/suite_runner.hpp"

namespace glint {

// What a run of cases needs from the flags: meshes, references, --report's images, --repeat.
RunOptions run_options(const CommonOptions& o, const DataPaths& paths, bool check_references);

// Every output location is tried before anything renders (OutputError
// otherwise): a read-only or full report directory is an output error, never a
// CRASH or FAIL of the shader. Marks --report INCOMPLETE until finish() is done.
// With --config, the course file is read (and, given the task, checked to
// have a total for it) here too, so that a bad one is an input error up front.
void check_outputs(const CommonOptions& o, std::string_view task = {});

// check_outputs, then runs the groups (isolated unless --no-isolation), PNGs into --report as cases finish.
RunReport run_groups(const std::vector<SuiteGroup>& groups, const CommonOptions& o, const DataPaths& paths,
                     bool check_references);

// Writes --json, --junit, --gradescope and --report (then drops the report
// directory's INCOMPLETE marker); OutputError when any write fails.
void write_outputs(const RunReport& report, const CommonOptions& o, std::ostream& out);

// Prints the text report and writes the outputs; returns the exit code.
ExitCode finish(const RunReport& report, const CommonOptions& o);
ExitCode finish(const RunReport& report, const CommonOptions& o, std::ostream& out, bool colour);

// The task's reference solution, shaders/<task>.vert and .frag.
ShaderPair reference_shaders(const DataPaths& paths, Task task);

// One group per task: its reference shaders and its cases (which must outlive the groups).
std::vector<SuiteGroup> reference_groups(const DataPaths& paths, const std::vector<CaseFile>& cases);

// Case files and directories from the command line; every case when empty.
std::vector<CaseFile> cases_from_args(const DataPaths& paths, const std::vector<std::string>& files);

}  // namespace glint
