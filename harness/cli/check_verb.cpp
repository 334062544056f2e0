// glint check --task T VERT FRAG | --project FILE: a student's shader pair
// against every case of a task (and, for a ShaderLabWeb project, its own scene).
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "cli/verbs.hpp"
#include "crosscheck/cross_check.hpp"
#include "grade/submission.hpp"
#include "project/project_case.hpp"
#include "project/project_file.hpp"
#include "report/gradescope_report.hpp"
#include "scene/param_overrides.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {

namespace {

namespace fs = std::filesystem;

struct CheckArgs {
    CommonOptions common;
    std::string task, vert, frag, project, assets, submission, cross_check;
    std::vector<std::string> binds, params;
};

// A temporary directory (an uploaded mesh; the images the cross-check needs
// without --report), removed when the check ends.
struct ScratchDir {
    fs::path path;
    void create() {
        std::string t = (fs::temp_directory_path() / "glint-project-XXXXXX").string();
        if (!::mkdtemp(t.data())) throw InputError(fmt::format("cannot create a temporary directory {}", t));
        path = t;
    }
    ~ScratchDir() {
        std::error_code ec;
        if (!path.empty()) fs::remove_all(path, ec);
    }
};

CaseOutcome not_applicable(const CaseFile& c, std::string reason) {
    CaseOutcome o;
    o.name = c.name;
    o.description = c.description;
    o.task = c.task;
    o.tolerance = c.tolerance;
    o.verdict = Verdict::not_applicable;
    o.reason = std::move(reason);
    return o;
}

bool absolute_obj(const CaseFile& c) { return c.mesh.kind == MeshKind::obj && fs::path(c.mesh.file).is_absolute(); }

// --submission DIR: the folder decides, as glint grade's classification does,
// whether it holds a shader pair or a ShaderLabWeb export.
CheckArgs with_submission(CheckArgs a) {
    if (a.submission.empty()) return a;
    if (!a.vert.empty() || !a.frag.empty() || !a.project.empty())
        throw InputError("--submission DIR finds the shaders itself: give it without VERT FRAG or --project");
    if (!fs::is_directory(a.submission)) throw InputError(fmt::format("--submission {}: not a directory", a.submission));
    const Submission s = inspect_submission(a.submission);
    const auto inside = [&](const fs::path& f) { return a.submission == "." ? f.string() : (fs::path(a.submission) / f).string(); };
    switch (s.kind) {
        case Submission::Kind::shader_pair:
            a.vert = inside(s.vertex);
            a.frag = inside(s.fragment);
            break;
        case Submission::Kind::project: a.project = inside(s.project); break;
        case Submission::Kind::invalid: throw InputError(fmt::format("--submission {}: {}", a.submission, s.problem));
    }
    return a;
}

int run_check(const CheckArgs& checked) {
    const CheckArgs a = with_submission(checked);
    const auto task = parse_task(a.task);
    if (!task) throw InputError(fmt::format("--task {}: not one of lambert, gouraud, phong, blinn-phong, flat", a.task));
    const bool shader_files = !a.vert.empty() || !a.frag.empty();
    if (a.project.empty() && (a.vert.empty() || a.frag.empty()))
        throw InputError("check needs the shader pair: VERT FRAG, or --project FILE (a ShaderLabWeb .json or .zip)");
    if (!a.project.empty() && shader_files)
        throw InputError("--project brings its own shaders: give either VERT FRAG or --project FILE");
    if (!a.assets.empty() && !fs::is_directory(a.assets))
        throw InputError(fmt::format("--assets {}: not a directory (ShaderLabWeb's public/assets)", a.assets));

    DataPaths paths = resolve_paths(a.common.root, a.common.meshes);
    const ParamOverrides params = parse_param_flags(a.params, *task);
    const BindOverrides user_binds = parse_bind_flags(a.binds);

    std::vector<CaseFile> cases;
    for (auto& c : load_cases(paths.cases()))
        if (c.task == *task) cases.push_back(std::move(c));
    if (cases.empty()) throw InputError(fmt::format("no cases for task {} in {}", a.task, paths.cases().string()));

    SuiteGroup group;
    std::optional<Project> project;
    ProjectBinding project_binding;
    ProjectCase project_scene;
    ScratchDir scratch;
    if (!a.project.empty()) {
        project = load_project(a.project);
        project_binding = bind_project(*project, user_binds);
        group.shaders = project->shaders;
        group.binds = project_binding.binds;
        if (project->mesh.uploaded) scratch.create();
        project_scene = project_case(*project, *task, user_binds, params, {a.assets, scratch.path});
        if (project_scene.c) cases.push_back(std::move(*project_scene.c));
    } else {
        group.shaders = {read_shader_file(a.vert), read_shader_file(a.frag)};
        group.binds = user_binds;
    }

    // --param: the same scene parameters in every case, so both paths see them.
    for (auto& c : cases) {
        apply_param_overrides(params, c.scene);
        if (!params.empty()) c.description += fmt::format(" [--param {}]", params.describe());
    }

    // OBJ meshes come from --meshes; without it ShaderLabWeb's public/assets
    // (--assets) holds the same teapot, and an uploaded mesh needs some directory.
    const bool substituted = paths.meshes.empty() && (!a.assets.empty() || !scratch.path.empty());
    if (paths.meshes.empty()) paths.meshes = !a.assets.empty() ? fs::path(a.assets) : scratch.path;
    std::vector<std::optional<CaseOutcome>> preset(cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
        const CaseFile& c = cases[i];
        std::error_code ec;  // a name too long to look up is as missing as an absent one
        if (substituted && c.mesh.needs_mesh_dir() && !absolute_obj(c) && !fs::exists(paths.meshes / c.mesh.file, ec))
            preset[i] = not_applicable(c, fmt::format("needs the OBJ mesh {}: say where it is with --meshes DIR", c.mesh.file));
        else
            group.cases.push_back(&c);
    }

    // The cross-check compares against llvmpipe's result.png of each case, so
    // the images are written somewhere even without --report.
    CommonOptions run_options = a.common;
    ScratchDir images;
    if (!a.cross_check.empty() && run_options.report.empty()) {
        images.create();
        run_options.report = images.path.string();
    }
    RunReport report;
    try {
        report = run_groups({group}, run_options, paths, false);
    } catch (const InputError& e) {
        // A binding error under --project is about the project's uniforms: name it.
        const std::string what = e.what();
        if (!project || what.rfind(project->file, 0) == 0) throw;
        throw InputError(fmt::format("{}: {}", project->file, what));
    }
    report.command = "check";
    report.task = a.task;

    if (!report.any_rejected()) {
        // Every case in its order, with those decided here.
        std::vector<CaseOutcome> ran = std::move(report.cases);
        report.cases.clear();
        for (size_t i = 0; i < cases.size(); ++i) {
            if (preset[i]) {
                report.cases.push_back(std::move(*preset[i]));
                continue;
            }
            for (auto& o : ran)
                if (o.name == cases[i].name) {
                    report.cases.push_back(std::move(o));
                    o.name.clear();
                    break;
                }
        }
        if (project && !project_scene.skipped.empty()) {
            CaseFile skipped;
            skipped.name = "project/" + project->stem;
            skipped.task = *task;
            skipped.description = "the project's own scene";
            report.cases.push_back(not_applicable(skipped, "not run: " + project_scene.skipped));
        }
    }
    if (project && !report.shaders.empty()) {
        auto& warnings = report.shaders.front().warnings;
        // A uniform the project lists but the shader does not use is ordinary
        // in ShaderLabWeb (its parser lists every declaration): no warning.
        std::erase_if(warnings, [&](const std::string& w) {
            for (const auto& [name, spec] : project_binding.from_project)
                if (w.rfind(fmt::format("--bind {}={}: the shader has no active variable", name, spec), 0) == 0) return true;
            return false;
        });
        std::vector<std::string> ours = project->warnings;
        ours.insert(ours.end(), project_binding.warnings.begin(), project_binding.warnings.end());
        warnings.insert(warnings.begin(), ours.begin(), ours.end());
    }

    std::optional<CrossCheckSummary> cross;
    if (a.cross_check == "browser")
        cross = cross_check_browser(report, {group.shaders, group.binds, group.cases, paths.meshes, run_options.report,
                                             a.common.report});
    const int code = finish(report, a.common);
    if (cross) {
        write_cross_check_text(std::cout, *cross);
        if (!cross->ran) std::cerr << "glint: --cross-check browser: not run: " << cross->not_run << "\n";
    }
    if ((params.light_position || params.light_direction) && !report.any_rejected() &&
        report.count(Verdict::not_applicable) == report.cases.size()) {
        std::cerr << fmt::format("glint: --param {} made every case's light {}, which the shader does not take: "
                                 "nothing was checked\n",
                                 params.light_position ? "light.position" : "light.direction",
                                 params.light_position ? "a point light" : "a directional light");
        return kExitUsage;
    }
    return code;
}

}  // namespace

Verb add_check_verb(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    auto* cmd = app.add_subcommand("check", "Check a student's shader pair against every case of a task");
    cmd->add_option("--task", args->task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    cmd->add_option("VERT", args->vert, "vertex shader file (or give --project)");
    cmd->add_option("FRAG", args->frag, "fragment shader file (or give --project)");
    cmd->add_option("--project", args->project,
                    "a ShaderLabWeb project (shaderlab.json, or shaderlab.zip holding state.json; current or legacy "
                    "format): its Model pass's shaders and uniforms (attachments bind, plain values are constants "
                    "unless the contract names the uniform), and its own scene as one more case, project/<name>");
    cmd->add_option("--assets", args->assets,
                    "ShaderLabWeb's public/assets directory: the teapot.obj and sphere.obj a project's scene uses "
                    "(without it that scene is skipped); also the OBJ cases' meshes when --meshes is not given");
    cmd->add_option("--bind", args->binds,
                    "NAME=SEMANTIC binds a shader variable to a scene quantity (ShaderLabWeb's attachment names, "
                    "e.g. \"Model Matrix\", \"Light Position\", case-insensitive); NAME=VALUE binds a constant "
                    "(true, 0.5, 1,0.5,0). NAME is the GLSL name: aPos, light.position, weights (every element) "
                    "or weights[1]")
        ->take_all();
    cmd->add_option("--param", args->params,
                    "KEY=VALUE sets a scene parameter in every case (and the project's scene), for shaders that bake "
                    "constants in: ka, kd, ks, shininess, object_color (or material.ka, ...), light.color (X,Y,Z), "
                    "light.position, light.direction. light.position / light.direction make every case's light that "
                    "point / directional light (direction: towards the light), so point-light cases become "
                    "directional ones and the reverse. A key the task's model does not read is an error")
        ->take_all();
    add_common_options(cmd, args->common, true);
    cmd->add_option("--cross-check", args->cross_check,
                    "browser: also draw every case in headless Chromium's WebGL 2 (ANGLE on SwiftShader) and compare "
                    "its pixels with llvmpipe's; where they differ away from edges the case gets an "
                    "\"implementation-dependent\" warning (the verdict stays llvmpipe's). No Chromium: a message, not a failure")
        ->check(CLI::IsMember({"browser"}));
    cmd->add_option("--submission", args->submission,
                    "a submission folder instead of VERT FRAG / --project: exactly one *.vert and one *.frag, or a "
                    "shaderlab.json, or one ShaderLabWeb *.zip (as glint grade classifies them)");
    return {cmd, [args] {
                // An autograder reads results.json whatever happened: an input error
                // (no shaders in the folder, an unbindable uniform) is written there too.
                try {
                    return run_check(*args);
                } catch (const InputError& e) {
                    if (!args->common.gradescope.empty())
                        write_file_atomically(args->common.gradescope, gradescope_input_error_text("check", args->task, e.what()));
                    throw;
                }
            }};
}

}  // namespace glint
