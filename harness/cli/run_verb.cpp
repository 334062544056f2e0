// glint run [CASE...]: case files with their task's reference shaders, and the
// CPU reference against the expected images in references/.
#include <map>
#include <memory>

#include "cli/verbs.hpp"

namespace glint {

namespace {

struct RunArgs {
    CommonOptions common;
    std::vector<std::string> files;
    bool no_reference_check = false;
};

ExitCode run_run(const RunArgs& a) {
    const DataPaths paths = resolve_paths(a.common.root, a.common.meshes);
    const auto cases = cases_from_args(paths, a.files);
    const std::vector<SuiteGroup> groups = reference_groups(paths, cases);
    RunReport report = run_groups(groups, a.common, paths, !a.no_reference_check);
    report.command = "run";
    return finish(report, a.common);
}

}  // namespace

Verb add_run_verb(CLI::App& app) {
    auto args = std::make_shared<RunArgs>();
    auto* cmd = app.add_subcommand("run", "Run case files with their task's reference shaders from shaders/, "
                                          "and check the CPU reference still reproduces references/");
    cmd->add_option("CASE", args->files, "case files or directories (default: every case)");
    cmd->add_flag("--no-reference-check", args->no_reference_check, "skip the comparison with references/");
    add_common_options(cmd, args->common, true);
    return {cmd, [args] { return run_run(*args); }};
}

}  // namespace glint
