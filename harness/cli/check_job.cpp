#include "cli/check_job.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "crosscheck/cross_check.hpp"
#include "grade/submission.hpp"
#include "grade/submission_files.hpp"
#include "project/project_case.hpp"
#include "project/project_file.hpp"
#include "scene/param_overrides.hpp"
#include "util/error.hpp"

namespace glint {

namespace {

namespace fs = std::filesystem;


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

}  // namespace

struct CheckJob::State {
    CheckArgs a;
    std::optional<Task> task;
    DataPaths paths;
    ParamOverrides params;
    std::vector<CaseFile> cases;
    SuiteGroup group;
    std::optional<Project> project;
    ProjectBinding project_binding;
    ProjectCase project_scene;
    ScratchDir scratch;
    ScratchDir images;        // the cross-check reads llvmpipe's result.png of each case, even without --report
    CommonOptions run_common; // a.common, with the image directory the GL work writes to
    std::vector<std::optional<CaseOutcome>> preset;

    void prepare();
    int finish(RunReport report, std::ostream& out, std::ostream& err, bool colour);
};

void CheckJob::State::prepare() {
    a = with_submission(a);
    run_common = a.common;
    if (!a.cross_check.empty() && run_common.report.empty()) {
        images.create();
        run_common.report = images.path.string();
    }
    task = parse_task(a.task);
    if (!task) throw InputError(fmt::format("--task {}: not one of lambert, gouraud, phong, blinn-phong, flat", a.task));
    const bool shader_files = !a.vert.empty() || !a.frag.empty();
    if (a.project.empty() && (a.vert.empty() || a.frag.empty()))
        throw InputError("check needs the shader pair: VERT FRAG, or --project FILE (a ShaderLabWeb .json or .zip)");
    if (!a.project.empty() && shader_files)
        throw InputError("--project brings its own shaders: give either VERT FRAG or --project FILE");
    if (!a.assets.empty() && !fs::is_directory(a.assets))
        throw InputError(fmt::format("--assets {}: not a directory (ShaderLabWeb's public/assets)", a.assets));

    paths = resolve_paths(a.common.root, a.common.meshes);
    params = parse_param_flags(a.params, *task);
    const auto precision = parse_precision_mode(a.precision);
    if (!precision) throw InputError(fmt::format("--precision {}: not one of browser, as-written", a.precision));
    const auto convention = parse_convention(a.convention);
    if (!convention)
        throw InputError(fmt::format("--convention {}: not one of shaderlab, three, three-raw", a.convention));
    group.options = {*convention, *precision};
    const BindOverrides user_binds = parse_bind_flags(a.binds);

    for (auto& c : load_cases(paths.cases()))
        if (c.task == *task) cases.push_back(std::move(c));
    if (cases.empty()) throw InputError(fmt::format("no cases for task {} in {}", a.task, paths.cases().string()));

    if (!a.project.empty()) {
        refuse_project_links(a.submission, a.project);
        project = load_project(a.project);
        project_binding = bind_project(*project, user_binds);
        group.shaders = project->shaders;
        group.binds = project_binding.binds;
        if (project->mesh.uploaded) scratch.create();
        project_scene = project_case(*project, *task, user_binds, params, {a.assets, scratch.path});
        if (project_scene.c) cases.push_back(std::move(*project_scene.c));
    } else {
        group.shaders = read_check_shaders(a.submission, a.vert, a.frag);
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
    preset.resize(cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
        const CaseFile& c = cases[i];
        std::error_code ec;  // a name too long to look up is as missing as an absent one
        if (substituted && c.mesh.needs_mesh_dir() && !absolute_obj(c) && !fs::exists(paths.meshes / c.mesh.file, ec))
            preset[i] = not_applicable(c, fmt::format("needs the OBJ mesh {}: say where it is with --meshes DIR", c.mesh.file));
        else
            group.cases.push_back(&c);
    }

    check_outputs(a.common);
}

int CheckJob::State::finish(RunReport report, std::ostream& out, std::ostream& err, bool colour) {
    report.command = "check";
    report.task = a.task;

    if (report.ran_cases()) {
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
        cross = cross_check_browser(report, {group.shaders, group.binds, group.cases, paths.meshes, run_common.report,
                                             a.common.report});
    const int code = glint::finish(report, a.common, out, colour);
    if (cross) {
        write_cross_check_text(out, *cross);
        if (!cross->ran) err << "glint: --cross-check browser: not run: " << cross->not_run << "\n";
    }
    if ((params.light_position || params.light_direction) && report.ran_cases() &&
        report.count(Verdict::not_applicable) == report.cases.size()) {
        err << fmt::format("glint: --param {} made every case's light {}, which the shader does not take: "
                                 "nothing was checked\n",
                                 params.light_position ? "light.position" : "light.direction",
                                 params.light_position ? "a point light" : "a directional light");
        return kExitUsage;
    }
    return code;
}


void add_check_options(CLI::App* cmd, CheckArgs& args) {
    cmd->add_option("--task", args.task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    cmd->add_option("VERT", args.vert, "vertex shader file (or give --project)");
    cmd->add_option("FRAG", args.frag, "fragment shader file (or give --project)");
    cmd->add_option("--project", args.project,
                    "a ShaderLabWeb project (shaderlab.json, or shaderlab.zip holding state.json; current or legacy "
                    "format): its Model pass's shaders and uniforms (attachments bind, plain values are constants "
                    "unless the contract names the uniform), and its own scene as one more case, project/<name>");
    cmd->add_option("--assets", args.assets,
                    "ShaderLabWeb's public/assets directory: the teapot.obj and sphere.obj a project's scene uses "
                    "(without it that scene is skipped); also the OBJ cases' meshes when --meshes is not given");
    cmd->add_option("--bind", args.binds,
                    "NAME=SEMANTIC binds a shader variable to a scene quantity (ShaderLabWeb's attachment names, "
                    "e.g. \"Model Matrix\", \"Light Position\", case-insensitive); NAME=VALUE binds a constant "
                    "(true, 0.5, 1,0.5,0); NAME=EXPRESSION a product of semantics and numbers with an optional "
                    "leading '-' and components (\"Light Position.x\", \"255*Object Color\", \"-Light Direction\", "
                    "\"Ambient*Object Color*Light Color\"); a sampler takes a 1x1 texture's colour R,G,B[,A]. "
                    "NAME is the GLSL name: aPos, light.position, weights (every element) or weights[1]")
        ->expected(1)  // one value per --bind, so that shader files after it stay positional
        ->allow_extra_args(false)
        ->take_all();
    cmd->add_option("--param", args.params,
                    "KEY=VALUE sets a scene parameter in every case (and the project's scene), for shaders that bake "
                    "constants in: ka, kd, ks, shininess, object_color (or material.ka, ...), light.color (X,Y,Z), "
                    "light.position, light.direction. light.position / light.direction make every case's light that "
                    "point / directional light (direction: towards the light), so point-light cases become "
                    "directional ones and the reverse. A key the task's model does not read is an error")
        ->expected(1)
        ->allow_extra_args(false)
        ->take_all();
    add_common_options(cmd, args.common, true);
    cmd->add_option("--precision", args.precision,
                    "browser (default): mediump and lowp run at highp, as desktop browsers run them, and a shader "
                    "that asks for them is also run as written and told whether it would pass at 16 bits (as phones "
                    "run it); as-written: the driver gets the shader unmodified (this llvmpipe evaluates mediump "
                    "and lowp at 16 bits)");
    cmd->add_option("--convention", args.convention,
                    "shaderlab (default): the sources as written; three: three.js ShaderMaterial, whose prelude "
                    "(modelMatrix, modelViewMatrix, projectionMatrix, viewMatrix, normalMatrix, cameraPosition, "
                    "isOrthographic; position, normal, uv; the GLSL ES 3.00 defines for attribute, varying, "
                    "gl_FragColor, texture2D) goes before each stage; three-raw: RawShaderMaterial, nothing added. "
                    "Under both, three.js's names bind to their scene quantities by default");
    cmd->add_option("--cross-check", args.cross_check,
                    "browser: also draw every case in headless Chromium's WebGL 2 (ANGLE on SwiftShader) and compare "
                    "its pixels with llvmpipe's; where they differ away from edges the case gets an "
                    "\"implementation-dependent\" warning (the verdict stays llvmpipe's). No Chromium: a message, not a failure")
        ->check(CLI::IsMember({"browser"}));
    cmd->add_option("--submission", args.submission,
                    "a submission folder instead of VERT FRAG / --project: exactly one *.vert and one *.frag, or a "
                    "shaderlab.json, or one ShaderLabWeb *.zip (as glint grade classifies them)");
}

CheckJob::CheckJob(const CheckArgs& args) : s_(std::make_unique<State>()) {
    s_->a = args;
    s_->prepare();
}

CheckJob::~CheckJob() = default;

const CommonOptions& CheckJob::common() const { return s_->a.common; }

std::string CheckJob::project_file() const { return s_->project ? s_->project->file : std::string(); }

SuiteJob CheckJob::suite() const {
    return {{s_->group}, run_options(s_->run_common, s_->paths, false), s_->a.common.limits()};
}

int CheckJob::finish(RunReport report, std::ostream& out, std::ostream& err, bool colour) {
    return s_->finish(std::move(report), out, err, colour);
}

}  // namespace glint
