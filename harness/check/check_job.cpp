#include "check/check_job.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "check/check_run.hpp"
#include "crosscheck/cross_check.hpp"
#include "check/submission.hpp"
#include "check/submission_files.hpp"
#include "project/project_case.hpp"
#include "repair/repair_search.hpp"
#include "run/isolated_validation.hpp"
#include "project/project_file.hpp"
#include "scene/param_overrides.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/png_io.hpp"

namespace glint {

namespace {

namespace fs = std::filesystem;


// A temporary directory (an uploaded mesh), removed when the check ends.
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
    std::vector<std::optional<CaseOutcome>> preset;

    void prepare();
    ExitCode finish(RunReport report, std::ostream& out, std::ostream& err, bool colour);
    std::optional<CrossCheckSummary> cross_check(RunReport& report) const;
};

void CheckJob::State::prepare() {
    a = with_submission(a);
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
        throw InputError(fmt::format("--convention {}: not one of shaderlab, three, three-raw, three-glsl3", a.convention));
    const auto zero_init = parse_zero_init_mode(a.zero_init);
    if (!zero_init) throw InputError(fmt::format("--zero-init {}: not one of browser, as-written", a.zero_init));
    group.options = {*convention, *precision, *zero_init, a.sanitizer != "off"};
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

    check_outputs(a.common, a.task);
    // The browser's launch (seconds, mostly its GPU process) beside the check's own run.
    if (a.cross_check == "browser") start_cross_check_browser();
}

ExitCode CheckJob::State::finish(RunReport report, std::ostream& out, std::ostream& err, bool colour) {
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

    if (!a.fix_out.empty() && report.repair && report.repair->fix) {
        const RepairCandidate& fix = *report.repair->fix;
        const fs::path dir = a.fix_out;
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) throw OutputError(fmt::format("--fix-out {}: {}", dir.string(), ec.message()));
        write_file_atomically(dir / fs::path(group.shaders.vertex.name).filename(), fix.vertex);
        write_file_atomically(dir / fs::path(group.shaders.fragment.name).filename(), fix.fragment);
    }
    const std::optional<CrossCheckSummary> cross = cross_check(report);
    const ExitCode code = glint::finish(report, a.common, out, colour);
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
        return ExitCode::usage;
    }
    return code;
}

// Where the cross-check finds Chromium and llvmpipe apart, the sanitizer's
// findings in that case say whether the shader itself met an undefined
// operation there: a fact about the case, said as one, not as the cause.
static std::string undefined_operations_met(const CaseOutcome& c) {
    std::vector<std::string> met;
    for (const auto& f : c.sanitizer)
        if (f.pixels > 0)
            met.push_back(f.line > 0 ? fmt::format("{} at {}:{} on {} px", f.operation, f.file, f.line, f.pixels)
                                     : fmt::format("{} in {} on {} px", f.operation, f.file, f.pixels));
    if (met.empty()) return "";
    return fmt::format("; the shader meets an undefined operation in this case ({}), which implementations may "
                       "resolve differently (glint's sanitizer)",
                       fmt::join(met, ", "));
}

// --cross-check browser: the compared cases' llvmpipe images (held in the report,
// sent by the child) against the browser's; what it finds goes into the report.
std::optional<CrossCheckSummary> CheckJob::State::cross_check(RunReport& report) const {
    if (a.cross_check != "browser") return std::nullopt;
    if (report.any_rejected()) {
        CrossCheckSummary s;
        s.not_run = "the shaders were rejected, so there is nothing to compare";
        return s;
    }
    CrossCheckInput in{group.shaders, std::nullopt, "", a.common.timeout_s, group.binds, {}, paths.meshes,
                       !a.common.report.empty()};
    for (const auto& outcome : report.cases) {
        if (outcome.verdict != Verdict::passed && outcome.verdict != Verdict::failed) continue;
        for (const CaseFile* c : group.cases)
            if (c->name == outcome.name) in.cases.push_back({c, outcome.shown});
    }
    if (in.cases.empty()) {
        CrossCheckSummary s;
        s.not_run = "no case passed or failed on llvmpipe, so there is nothing to compare";
        return s;
    }
    // The bindings need glslang's reflection here, in the parent: it runs in a
    // child under the check's own limits, as it did in the check's child.
    IsolatedValidation v = validate_isolated(group.shaders, a.common.limits());
    in.validation = std::move(v.result);
    in.validation_failure = std::move(v.failure);
    CrossCheckSummary s = cross_check_browser(in);
    const fs::path dir = a.common.report;
    if (!dir.empty() && !s.page.empty()) write_file_atomically(dir / "cross-check.html", s.page);
    for (const CaseAgreement& c : s.cases)
        for (auto& outcome : report.cases) {
            if (outcome.name != c.name) continue;
            if (!c.warning.empty()) outcome.warnings.push_back(c.warning + undefined_operations_met(outcome));
            if (c.agreement) outcome.cross_check = c.agreement;
            if (!dir.empty() && !c.browser.pixels.empty()) {
                write_png(dir / c.name / "browser.png", c.browser);
                write_png(dir / c.name / "browser-diff.png", c.difference);
            }
        }
    if (!s.shader_warning.empty() && !report.shaders.empty()) report.shaders.front().warnings.push_back(s.shader_warning);
    if (!s.no_sandbox.empty() && !report.shaders.empty())
        report.shaders.front().warnings.push_back(
            fmt::format("cross-check: Chromium ran as {} without its sandbox: {}", s.chromium_user, s.no_sandbox));
    return s;
}


CheckJob::CheckJob(const CheckArgs& args) : s_(std::make_unique<State>()) {
    s_->a = args;
    s_->prepare();
}

CheckJob::~CheckJob() = default;

const CommonOptions& CheckJob::common() const { return s_->a.common; }

std::string CheckJob::project_file() const { return s_->project ? s_->project->file : std::string(); }

SuiteJob CheckJob::suite() const {
    RunOptions options = run_options(s_->a.common, s_->paths, false);
    if (!s_->a.cross_check.empty()) {
        // The cross-check compares llvmpipe's images in memory: the child sends them.
        options.keep_images = true;
        options.send_shown_images = true;
    }
    if (!s_->a.no_fix) {
        RepairOptions repair;
        // The budget is work (case renders); the search shares the child's CPU
        // limit with the cases and stops before it, and never runs longer in
        // wall time than --timeout (the child's wall backstop is twice that).
        repair.max_renders = s_->a.fix_budget;
        repair.cpu_limit_s = s_->a.common.no_isolation ? 0.0 : s_->a.common.timeout_s;
        repair.wall_cap_s = s_->a.common.timeout_s;
        if (s_->a.fix_wall_cap_s > 0) {
            repair.wall_cap_s = s_->a.fix_wall_cap_s;
            repair.wall_cap_option = "--fix-wall-cap";
        }
        options.after_failing_group = [repair](const GroupRun& run) { return repair_search(run, repair); };
    }
    return {{s_->group}, std::move(options), s_->a.common.limits()};
}

ExitCode CheckJob::finish(RunReport report, std::ostream& out, std::ostream& err, bool colour) {
    return s_->finish(std::move(report), out, err, colour);
}

}  // namespace glint
