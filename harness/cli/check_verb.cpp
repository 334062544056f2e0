// glint check --task T VERT FRAG: a student's shader pair against every case of a task.
#include <memory>

#include <fmt/format.h>

#include "cli/verbs.hpp"
#include "util/error.hpp"

namespace glint {

namespace {

struct CheckArgs {
    CommonOptions common;
    std::string task, vert, frag;
    std::vector<std::string> binds;
};

int run_check(const CheckArgs& a) {
    const auto task = parse_task(a.task);
    if (!task) throw InputError(fmt::format("--task {}: not one of lambert, gouraud, phong, blinn-phong, flat", a.task));
    const DataPaths paths = resolve_paths(a.common.root, a.common.meshes);
    const auto cases = load_cases(paths.cases());
    SuiteGroup group{{read_shader_file(a.vert), read_shader_file(a.frag)}, parse_bind_flags(a.binds), {}};
    for (const auto& c : cases)
        if (c.task == *task) group.cases.push_back(&c);
    if (group.cases.empty()) throw InputError(fmt::format("no cases for task {} in {}", a.task, paths.cases().string()));
    RunReport report = run_groups({group}, a.common, paths, false);
    report.command = "check";
    report.task = a.task;
    return finish(report, a.common);
}

}  // namespace

Verb add_check_verb(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    auto* cmd = app.add_subcommand("check", "Check a student's shader pair against every case of a task");
    cmd->add_option("--task", args->task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    cmd->add_option("VERT", args->vert, "vertex shader file")->required();
    cmd->add_option("FRAG", args->frag, "fragment shader file")->required();
    cmd->add_option("--bind", args->binds,
                    "NAME=SEMANTIC binds a shader variable to a scene quantity (ShaderLabWeb's attachment names, "
                    "e.g. \"Model Matrix\", \"Light Position\", case-insensitive); NAME=VALUE binds a constant")
        ->take_all();
    add_common_options(cmd, args->common, true);
    return {cmd, [args] { return run_check(*args); }};
}

}  // namespace glint
