// glint export --piglit --task T [VERT FRAG] --out DIR: one piglit
// .shader_test per case of the task (export/piglit_export.hpp), for the task's
// reference shaders or the given pair, so piglit's shader_runner can check the
// GL path on its own (`PIGLIT_PLATFORM=surfaceless_egl shader_runner_gles3 FILE -auto -fbo`).
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/verbs.hpp"
#include "export/piglit_export.hpp"
#include "run/case_runner.hpp"
#include "run/isolated_validation.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {

namespace {

namespace fs = std::filesystem;

struct ExportArgs {
    CommonOptions common;  // --root, --meshes
    bool piglit = false;
    std::string task, vert, frag, out;
    std::vector<std::string> binds;
    int probes = 48;
    double timeout_s = 10.0, memory_limit_mib = 8192;
    IsolationLimits limits() const { return {timeout_s, size_t(memory_limit_mib * 1024 * 1024)}; }
};

ExitCode run_export(const ExportArgs& a) {
    if (!a.piglit) throw InputError("export needs a format: --piglit (the only one so far)");
    const auto task = parse_task(a.task);
    if (!task) throw InputError(fmt::format("--task {}: not one of lambert, gouraud, phong, blinn-phong, flat", a.task));
    if (a.vert.empty() != a.frag.empty()) throw InputError("export takes both VERT and FRAG, or neither (the task's reference shaders)");
    const DataPaths paths = resolve_paths(a.common.root, a.common.meshes);
    const ShaderPair shaders = a.vert.empty() ? reference_shaders(paths, *task)
                                              : ShaderPair{read_shader_file(a.vert), read_shader_file(a.frag)};
    // glslang in a child under --timeout and --memory-limit: a macro bomb in a
    // student's shader grows glslang to gigabytes, and its deep expression
    // trees overflow the stack.
    // shader_runner compiles on the driver too: its verdict counts, and only the
    // attributes it keeps may be [vertex data] columns. Both in the child.
    const IsolatedValidation isolated = validate_isolated(shaders, a.limits(), true);
    if (!isolated.result) {
        std::cerr << "glint: " << isolated.failure << ": nothing to export\n";
        return ExitCode::rejected;
    }
    const ValidationResult& v = *isolated.result;
    if (!v.ok) {
        for (const auto& d : v.diagnostics) std::cerr << d.format() << "\n";
        std::cerr << "glint: glslang rejects the shaders: nothing to export\n";
        return ExitCode::rejected;
    }
    if (!isolated.driver_ok) {
        for (const auto& d : isolated.driver_diagnostics) std::cerr << d << "\n";
        std::cerr << "glint: the driver rejects the shaders: nothing to export\n";
        return ExitCode::rejected;
    }
    const std::vector<std::string>& active_attributes = isolated.active_attributes;
    const Binding binding = resolve_binding(v.reflection, parse_bind_flags(a.binds));
    const LightSupport light = light_support(binding);
    size_t written = 0, skipped = 0;
    for (const auto& c : load_cases(paths.cases())) {
        if (c.task != *task) continue;
        if (!supports(light, c.scene.light.type) || (c.mesh.needs_mesh_dir() && paths.meshes.empty())) {
            std::cout << fmt::format("skipped {}: {}\n", c.name,
                                     c.mesh.needs_mesh_dir() && paths.meshes.empty() ? "needs --meshes" : "light type");
            ++skipped;
            continue;
        }
        const Scene scene = build_scene(c, paths.meshes);
        PiglitExportOptions options;
        options.max_probes = a.probes;
        options.active_attributes = active_attributes;
        const PiglitTest test = piglit_shader_test(shaders, v.version, binding, c, scene, options);
        const fs::path file = fs::path(a.out) / (c.name + ".shader_test");
        fs::create_directories(file.parent_path());
        write_file_atomically(file, test.text);
        ++written;
    }
    std::cout << fmt::format("{} piglit tests written to {} ({} cases skipped)\n", written, a.out, skipped);
    return written ? ExitCode::pass : ExitCode::usage;
}

}  // namespace

Verb add_export_verb(CLI::App& app) {
    auto args = std::make_shared<ExportArgs>();
    auto* cmd = app.add_subcommand(
        "export", "Write each case of a task as a piglit .shader_test (shaders, mesh, the uniforms glint uploads, "
                  "probes of the CPU reference with glint's tolerance), for piglit's shader_runner");
    cmd->add_flag("--piglit", args->piglit, "piglit's shader_test format (required)");
    cmd->add_option("--task", args->task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    cmd->add_option("VERT", args->vert, "vertex shader (default: the task's reference solution)");
    cmd->add_option("FRAG", args->frag, "fragment shader");
    cmd->add_option("--bind", args->binds, "NAME=SEMANTIC or NAME=VALUE, as for check")->take_all();
    cmd->add_option("--out", args->out, "directory for the .shader_test files (OUT/<case>.shader_test)")->required();
    cmd->add_option("--probes", args->probes, "probes per file (default 48)")->check(CLI::Range(1, 100000));
    add_common_options(cmd, args->common, false);
    add_limit_options(cmd, args->timeout_s, args->memory_limit_mib, "glslang's validation of the shaders");
    return {cmd, [args] { return run_export(*args); }};
}

}  // namespace glint
