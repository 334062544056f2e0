// glint: checks GLSL lighting shaders against CPU references of the handout's
// models. Verbs: check (a student's shaders against a task's cases), run (case
// files with their reference shaders), bless (regenerate references/).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "case/case_file.hpp"
#include "cli/paths.hpp"
#include "reference/reference_renderer.hpp"
#include "report/image_report.hpp"
#include "report/json_report.hpp"
#include "report/text_report.hpp"
#include "run/case_runner.hpp"
#include "run/reference_images.hpp"
#include "run/suite_runner.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace {

using namespace glint;
namespace fs = std::filesystem;

constexpr int kExitUsage = 3;

struct CommonOptions {
    std::string root, meshes, json, report;
    double timeout_s = 10.0;
    double memory_limit_mib = 8192;
    bool no_isolation = false;

    IsolationLimits limits() const { return {timeout_s, size_t(memory_limit_mib * 1024 * 1024)}; }
};

void add_common(CLI::App* app, CommonOptions& o, bool outputs) {
    app->add_option("--root", o.root, "glint data root holding cases/, shaders/, references/ (default: $GLINT_ROOT, else the source tree)");
    app->add_option("--meshes", o.meshes, "directory of OBJ meshes that cases name (default: $GLINT_MESHES); OBJ cases are n/a without it");
    if (outputs) {
        app->add_option("--json", o.json, "write the full report as JSON to FILE");
        app->add_option("--report", o.report, "write per-case result/reference/error PNGs, report.json and summary.txt to DIR");
        app->add_option("--timeout", o.timeout_s, "wall-time limit in seconds for each shader pair's child process (default 10)")
            ->check(CLI::PositiveNumber);
        app->add_option("--memory-limit", o.memory_limit_mib,
                        "address-space limit in MiB for each child process (default 8192; 0 = none)")
            ->check(CLI::NonNegativeNumber);
        app->add_flag("--no-isolation", o.no_isolation,
                      "run the GL work in this process (no time or memory limit; for debugging)");
    }
}

RunReport run_groups(const std::vector<SuiteGroup>& groups, const CommonOptions& o, const DataPaths& paths,
                     bool check_references) {
    RunOptions ro;
    ro.mesh_dir = paths.meshes;
    if (check_references) ro.references_dir = paths.references();
    ro.image_dir = o.report;
    return o.no_isolation ? run_suite(groups, ro) : run_suite_isolated(groups, ro, o.limits());
}

int finish(const RunReport& report, const CommonOptions& o) {
    write_text_report(std::cout, report, colour_wanted(1));
    if (!o.json.empty()) write_file_atomically(o.json, to_json(report).dump(2) + "\n");
    if (!o.report.empty()) {
        write_report_dir(o.report, report);
        std::cout << "report written to " << o.report << "\n";
    }
    return report.exit_code();
}

ShaderPair reference_shaders(const DataPaths& paths, Task task) {
    const std::string stem = (paths.shaders() / task_info(task).name).string();
    return {read_shader_file(stem + ".vert"), read_shader_file(stem + ".frag")};
}

int check(const CommonOptions& o, const std::string& task_name, const std::string& vert, const std::string& frag,
          const std::vector<std::string>& binds) {
    const auto task = parse_task(task_name);
    if (!task) throw InputError(fmt::format("--task {}: not one of lambert, gouraud, phong, blinn-phong, flat", task_name));
    const DataPaths paths = resolve_paths(o.root, o.meshes);
    const auto cases = load_cases(paths.cases());
    SuiteGroup group{{read_shader_file(vert), read_shader_file(frag)}, parse_bind_flags(binds), {}};
    for (const auto& c : cases)
        if (c.task == *task) group.cases.push_back(&c);
    if (group.cases.empty()) throw InputError(fmt::format("no cases for task {} in {}", task_name, paths.cases().string()));
    RunReport report = run_groups({group}, o, paths, false);
    report.command = "check";
    report.task = task_name;
    return finish(report, o);
}

std::vector<CaseFile> cases_from_args(const DataPaths& paths, const std::vector<std::string>& files) {
    if (files.empty()) return load_cases(paths.cases());
    std::vector<CaseFile> out;
    for (const auto& f : files) {
        if (!fs::exists(f)) throw InputError(fmt::format("{}: no such case file", f));
        if (fs::is_directory(f)) {
            for (auto& c : load_cases(f, paths.cases())) out.push_back(std::move(c));
        } else {
            out.push_back(parse_case_file(f, paths.cases()));
        }
    }
    return out;
}

int run(const CommonOptions& o, const std::vector<std::string>& files, bool check_references) {
    const DataPaths paths = resolve_paths(o.root, o.meshes);
    const auto cases = cases_from_args(paths, files);
    std::map<Task, SuiteGroup> by_task;
    for (const auto& c : cases) {
        auto [it, inserted] = by_task.try_emplace(c.task);
        if (inserted) it->second.shaders = reference_shaders(paths, c.task);
        it->second.cases.push_back(&c);
    }
    std::vector<SuiteGroup> groups;
    for (auto& [task, g] : by_task) groups.push_back(std::move(g));
    RunReport report = run_groups(groups, o, paths, check_references);
    report.command = "run";
    return finish(report, o);
}

int bless(const CommonOptions& o, const std::vector<std::string>& files) {
    const DataPaths paths = resolve_paths(o.root, o.meshes);
    const auto cases = cases_from_args(paths, files);
    size_t written = 0, skipped = 0;
    for (const auto& c : cases) {
        if (c.mesh.kind == MeshKind::obj && paths.meshes.empty()) {
            std::cout << fmt::format("skipped {}: needs the OBJ mesh {} (--meshes DIR)\n", c.name, c.mesh.file);
            ++skipped;
            continue;
        }
        const Scene scene = build_scene(c, paths.meshes);
        const ReferenceImage ref = render_reference(scene, Formulation{}, c.tolerance.coverage_margin);
        bless_reference(ref.exact, paths.references(), c.name);
        std::cout << fmt::format("blessed {}\n", reference_path(paths.references(), c.name).string());
        ++written;
    }
    std::cout << fmt::format("{} reference images written, {} skipped\n", written, skipped);
    return skipped ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"glint: a headless conformance harness for GLSL lighting shaders (ShaderLabWeb conventions).\n"
                 "Exit codes: 0 every case passes, 1 some case fails, 2 a shader was rejected, 3 usage or input error."};
    app.require_subcommand(1);
    app.set_version_flag("--version", "glint 0.1.0");

    CommonOptions common;
    std::string task, vert, frag;
    std::vector<std::string> binds, files;
    bool no_reference_check = false;

    auto* check_cmd = app.add_subcommand("check", "Check a student's shader pair against every case of a task");
    check_cmd->add_option("--task", task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    check_cmd->add_option("VERT", vert, "vertex shader file")->required();
    check_cmd->add_option("FRAG", frag, "fragment shader file")->required();
    check_cmd->add_option("--bind", binds,
                          "NAME=SEMANTIC binds a shader variable to a scene quantity (ShaderLabWeb's attachment names, "
                          "e.g. \"Model Matrix\", \"Light Position\", case-insensitive); NAME=VALUE binds a constant")
        ->take_all();
    add_common(check_cmd, common, true);

    auto* run_cmd = app.add_subcommand("run", "Run case files with their task's reference shaders from shaders/, "
                                              "and check the CPU reference still reproduces references/");
    run_cmd->add_option("CASE", files, "case files or directories (default: every case)");
    run_cmd->add_flag("--no-reference-check", no_reference_check, "skip the comparison with references/");
    add_common(run_cmd, common, true);

    auto* bless_cmd = app.add_subcommand("bless", "Regenerate references/ (16-bit PNG) from the CPU reference");
    bless_cmd->add_option("CASE", files, "case files or directories (default: every case)");
    add_common(bless_cmd, common, false);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitUsage;
    }

    try {
        if (*check_cmd) return check(common, task, vert, frag, binds);
        if (*run_cmd) return run(common, files, !no_reference_check);
        if (*bless_cmd) return bless(common, files);
    } catch (const InputError& e) {
        std::cerr << "glint: " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << "glint: internal error: " << e.what() << "\n";
        return 4;
    }
    return kExitUsage;
}
