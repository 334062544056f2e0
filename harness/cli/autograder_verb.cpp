// glint autograder --task T --out DIR: a ready Gradescope autograder for one
// task, with the check's flags baked in: DIR/autograder.zip (run_autograder,
// setup.sh and a self-contained glint), and the two scripts beside it to read.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "check/data_paths.hpp"
#include "cli/verbs.hpp"
#include "grade/autograder_bundle.hpp"
#include "grade/autograder_script.hpp"
#include "report/course_file.hpp"
#include "util/input_limits.hpp"
#include "scene/param_overrides.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

#ifndef GLINT_VERSION
#define GLINT_VERSION "unknown"
#endif
// What setup.sh checks the image against: this build's architecture and the
// ELF interpreter of its C library.
#if defined(__x86_64__)
#define GLINT_ARCH "x86_64"
#define GLINT_LOADER "/lib64/ld-linux-x86-64.so.2"
#elif defined(__aarch64__)
#define GLINT_ARCH "aarch64"
#define GLINT_LOADER "/lib/ld-linux-aarch64.so.1"
#else
#error "glint autograder: add this architecture's name and ELF interpreter"
#endif

namespace glint {

namespace {

namespace fs = std::filesystem;

struct AutograderArgs {
    std::string task, out, root, meshes, config;
    std::vector<std::string> binds, params;
    double timeout_s = 30.0;
    bool scripts_only = false;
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
    const DataPaths data = resolve_paths(a.root, a.meshes);
    const fs::path exe = executable_path();
    if (exe.empty()) throw InputError("cannot tell where this glint is (/proc/self/exe) to put it in the bundle");
    // Read now, as every check will read it: a bad course file fails here, not on the first student.
    std::string course_text;
    if (!a.config.empty()) {
        course_text = read_capped_file(a.config, kMaxCaseBytes, "course file");
        check_course_task(parse_course_text(course_text, a.config), a.task);
    }

    AutograderSpec spec;
    spec.task = a.task;
    spec.glint_version = GLINT_VERSION;
    spec.c_library_version = c_library_version();
    spec.architecture = GLINT_ARCH;
    spec.loader = GLINT_LOADER;
    spec.check_args = {"--timeout", fmt::format("{}", a.timeout_s)};
    for (const auto& b : a.binds) spec.check_args.insert(spec.check_args.end(), {"--bind", b});
    for (const auto& p : a.params) spec.check_args.insert(spec.check_args.end(), {"--param", p});

    const fs::path out = a.out;
    fs::create_directories(out);
    BundleSpec bundle;
    bundle.glint_exe = exe;
    bundle.data_root = data.root;
    bundle.meshes = data.meshes;
    bundle.trace_root = default_data_root();
    bundle.work = out / "bundle-trace";
    spec.course = !a.config.empty();
    bundle.course = course_text;
    bundle.run_autograder = run_autograder_script(spec);
    bundle.setup = setup_script(spec);
    write_executable(out / "run_autograder", bundle.run_autograder);
    write_executable(out / "setup.sh", bundle.setup);
    if (spec.course) write_file_atomically(out / "course.toml", course_text);
    if (a.scripts_only) {
        std::cout << fmt::format("wrote {0}/run_autograder and {0}/setup.sh for --task {1} (no zip: --scripts-only)\n",
                                 out.string(), a.task);
        return ExitCode::pass;
    }
    std::cout << fmt::format("tracing what `glint check` loads (the Lambert solution, LD_DEBUG=files) ...\n");
    std::cout.flush();
    const BundleSummary summary = write_autograder_zip(bundle, out / "autograder.zip");

    std::string contents = fmt::format("# the shared libraries in {}/autograder.zip: zip path, size, loaded from\n",
                                       out.string());
    for (const auto& l : summary.libraries)
        contents += fmt::format("{}\t{}\t{}\n", l.zip_path, l.size, l.source.string());
    write_file_atomically(out / "autograder-libraries.txt", contents);
    const auto mib = [](std::uintmax_t b) { return static_cast<double>(b) / (1024.0 * 1024.0); };
    std::cout << fmt::format(
        "wrote {0}/autograder.zip ({1:.1f} MiB) for --task {2}: run_autograder, setup.sh, glint and its data "
        "({3} files{4}), {5} shared libraries ({6:.1f} MiB unpacked; listed in {0}/autograder-libraries.txt); "
        "the C library is the image's: glibc {7} or newer (Gradescope's Ubuntu 24.04 base image, not 22.04)\n"
        "upload {0}/autograder.zip to Gradescope\n",
        out.string(), mib(summary.zip_bytes), a.task, summary.data_files,
        data.meshes.empty() ? ", no meshes: OBJ cases are n/a" : ", meshes from " + data.meshes.string(),
        summary.libraries.size(), mib(summary.library_bytes), spec.c_library_version);
    return ExitCode::pass;
}

}  // namespace

Verb add_autograder_verb(CLI::App& app) {
    auto args = std::make_shared<AutograderArgs>();
    auto* cmd = app.add_subcommand("autograder", "Write a Gradescope autograder zip (run_autograder, setup.sh, a self-contained glint) for a task");
    cmd->add_option("--task", args->task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    cmd->add_option("--out", args->out, "directory for autograder.zip (and its run_autograder and setup.sh to read; created)")
        ->required();
    cmd->add_option("--bind", args->binds, "NAME=SEMANTIC or NAME=VALUE, passed to every check (see glint check --help)")
        ->take_all();
    cmd->add_option("--param", args->params, "KEY=VALUE, passed to every check (see glint check --help)")->take_all();
    cmd->add_option("--timeout", args->timeout_s, "CPU-time limit per submission's shaders in seconds, as check's --timeout (default 30)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--root", args->root,
                    "data root whose cases/, shaders/, references/ the bundle carries (default: $GLINT_ROOT, else glint's own)");
    cmd->add_flag("--scripts-only", args->scripts_only,
                  "write run_autograder and setup.sh but no zip (to read them, or to run run_autograder with GLINT=... "
                  "against a simulated /autograder)");
    cmd->add_option("--meshes", args->meshes, "directory of OBJ meshes the bundle carries (default: $GLINT_MESHES; none: OBJ cases are n/a)");
    cmd->add_option("--config", args->config,
                    "a course file (TOML: total points, weights and visibility per case; docs/grading-at-scale.md), "
                    "carried in the zip as course.toml beside run_autograder, which checks every submission with it");
    return {cmd, [args] { return run_autograder_verb(*args); }};
}

}  // namespace glint
