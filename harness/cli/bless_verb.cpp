// glint bless [CASE...]: regenerate references/ from the CPU reference.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/verbs.hpp"
#include "reference/reference_renderer.hpp"
#include "run/case_runner.hpp"
#include "run/reference_images.hpp"

namespace glint {

namespace {

struct BlessArgs {
    CommonOptions common;
    std::vector<std::string> files;
};

ExitCode run_bless(const BlessArgs& a) {
    const DataPaths paths = resolve_paths(a.common.root, a.common.meshes);
    const auto cases = cases_from_args(paths, a.files);
    size_t written = 0, skipped = 0;
    for (const auto& c : cases) {
        if (c.mesh.needs_mesh_dir() && paths.meshes.empty()) {
            std::cout << fmt::format("skipped {}: needs the OBJ mesh {} (--meshes DIR)\n", c.name, c.mesh.file);
            ++skipped;
            continue;
        }
        const Scene scene = build_scene(c, paths.meshes);
        const ReferenceImage ref = render_reference(scene, Formulation{}, c.tolerance.coverage_margin);
        bless_reference(exact_image(ref), paths.references(), c.name);
        std::cout << fmt::format("blessed {}\n", reference_path(paths.references(), c.name).string());
        ++written;
    }
    std::cout << fmt::format("{} reference images written, {} skipped\n", written, skipped);
    return skipped ? ExitCode::fail : ExitCode::pass;
}

}  // namespace

Verb add_bless_verb(CLI::App& app) {
    auto args = std::make_shared<BlessArgs>();
    auto* cmd = app.add_subcommand("bless", "Regenerate references/ (16-bit PNG) from the CPU reference");
    cmd->add_option("CASE", args->files, "case files or directories (default: every case)");
    add_common_options(cmd, args->common, false);
    return {cmd, [args] { return run_bless(*args); }};
}

}  // namespace glint
