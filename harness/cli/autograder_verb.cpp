// glint autograder --task T --out DIR: a ready Gradescope autograder (its
// run_autograder and setup.sh) for one task, with the check's flags baked in.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/verbs.hpp"
#include "grade/autograder_script.hpp"
#include "scene/param_overrides.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

#ifndef GLINT_VERSION
#define GLINT_VERSION "unknown"
#endif
#ifndef GLINT_RUNTIME_PACKAGES
#define GLINT_RUNTIME_PACKAGES "libegl1 libegl-mesa0 libgl1-mesa-dri"
#endif

namespace glint {

namespace {

namespace fs = std::filesystem;

struct AutograderArgs {
    std::string task, out, deb;
    std::vector<std::string> binds, params;
    double timeout_s = 30.0;
};

void write_executable(const fs::path& path, const std::string& text) {
    write_file_atomically(path, text);
    fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
}

ExitCode run_autograder_verb(const AutograderArgs& a) {
    const auto task = parse_task(a.task);
    if (!task) throw InputError(fmt::format("--task {}: not one of lambert, gouraud, phong, blinn-phong, flat", a.task));
    // The flags are checked now, not when the first student submits.
    parse_bind_flags(a.binds);
    parse_param_flags(a.params, *task);
    if (!a.deb.empty() && !fs::is_regular_file(a.deb)) throw InputError(fmt::format("--deb {}: no such file", a.deb));

    AutograderSpec spec;
    spec.task = a.task;
    spec.glint_version = GLINT_VERSION;
    spec.runtime_packages = GLINT_RUNTIME_PACKAGES;
    spec.check_args = {"--timeout", fmt::format("{}", a.timeout_s)};
    for (const auto& b : a.binds) spec.check_args.insert(spec.check_args.end(), {"--bind", b});
    for (const auto& p : a.params) spec.check_args.insert(spec.check_args.end(), {"--param", p});

    const fs::path out = a.out;
    fs::create_directories(out);
    if (!a.deb.empty()) {
        spec.deb_file = fs::path(a.deb).filename().string();
        fs::copy_file(a.deb, out / spec.deb_file, fs::copy_options::overwrite_existing);
    }
    write_executable(out / "run_autograder", run_autograder_script(spec));
    write_executable(out / "setup.sh", setup_script(spec));
    std::cout << fmt::format("wrote {0}/run_autograder and {0}/setup.sh for --task {1}{2}\n"
                             "zip them with glint's .deb (cpack -G DEB in build/release) and upload the zip to Gradescope\n",
                             out.string(), a.task, spec.deb_file.empty() ? "" : " and " + spec.deb_file);
    return ExitCode::pass;
}

}  // namespace

Verb add_autograder_verb(CLI::App& app) {
    auto args = std::make_shared<AutograderArgs>();
    auto* cmd = app.add_subcommand("autograder", "Write a Gradescope autograder (run_autograder, setup.sh) for a task");
    cmd->add_option("--task", args->task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    cmd->add_option("--out", args->out, "directory for run_autograder and setup.sh (created)")->required();
    cmd->add_option("--bind", args->binds, "NAME=SEMANTIC or NAME=VALUE, passed to every check (see glint check --help)")
        ->take_all();
    cmd->add_option("--param", args->params, "KEY=VALUE, passed to every check (see glint check --help)")->take_all();
    cmd->add_option("--timeout", args->timeout_s, "CPU-time limit per submission's shaders in seconds, as check's --timeout (default 30)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--deb", args->deb, "glint's .deb to copy beside setup.sh (which installs it)");
    return {cmd, [args] { return run_autograder_verb(*args); }};
}

}  // namespace glint
