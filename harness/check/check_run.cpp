#include "check/check_run.hpp"

#include <algorithm>
#include <thread>

#include <iostream>
#include <map>

#include <fmt/format.h>

#include "report/course_file.hpp"
#include "report/gradescope_report.hpp"
#include "report/image_report.hpp"
#include "outcome/outcome_json.hpp"
#include "report/junit_report.hpp"
#include "report/text_report.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

// Present while glint writes a report directory: one killed half-way (its
// case PNGs there, no report.json or index.html) says so.
constexpr const char* kIncompleteMarker = "INCOMPLETE";

}  // namespace

void check_outputs(const CommonOptions& o, std::string_view task) {
    if (!o.config.empty()) {
        if (o.gradescope.empty())
            throw InputError(fmt::format("--config {}: only --gradescope reads a course file; give --gradescope FILE too",
                                         o.config));
        const CourseFile course = load_course_file(o.config);
        if (!task.empty()) check_course_task(course, task);
    }
    if (!o.json.empty()) check_file_writable(o.json, "--json");
    if (!o.junit.empty()) check_file_writable(o.junit, "--junit");
    if (!o.gradescope.empty()) check_file_writable(o.gradescope, "--gradescope");
    if (!o.report.empty()) {
        check_dir_writable(o.report, "--report");
        write_file_atomically(fs::path(o.report) / kIncompleteMarker,
                              "glint is writing this report, or was stopped before it finished: "
                              "until this file is gone the directory is not a whole report.\n");
    }
}

RunOptions run_options(const CommonOptions& o, const DataPaths& paths, bool check_references) {
    RunOptions ro;
    ro.mesh_dir = paths.meshes;
    if (check_references) ro.references_dir = paths.references();
    if (!o.report.empty()) {
        // The PNGs are written where the images are: in the child that judged the case.
        ro.keep_images = true;
        ro.on_case_judged = [dir = fs::path(o.report), failing_only = o.images == "failing"](const CaseOutcome& c) {
            if (!failing_only || is_failure(c.verdict)) write_case_images(dir, c);
        };
    }
    ro.repeat = o.repeat;
    ro.estimate_spread = o.estimate_spread;
    // Judging on every core, except when timing renders (--repeat): a render
    // timed beside busy judging threads would measure the contention. The
    // cores that judging cases side by side leaves idle go to each case's reference.
    const int cores = int(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
    ro.judge_threads = o.repeat > 1 ? 1 : cores;
    ro.reference_threads = std::max(1, cores / ro.judge_threads);
    return ro;
}

RunReport run_groups(const std::vector<SuiteGroup>& groups, const CommonOptions& o, const DataPaths& paths,
                     bool check_references) {
    check_outputs(o);
    const RunOptions ro = run_options(o, paths, check_references);
    return o.no_isolation ? run_suite(groups, ro) : run_suite_isolated(groups, ro, o.limits());
}

void write_outputs(const RunReport& report, const CommonOptions& o, std::ostream& out) {
    if (!o.json.empty()) write_file_atomically(o.json, dump_json(to_json(report), 2) + "\n");
    if (!o.junit.empty()) write_file_atomically(o.junit, to_junit_xml(report));
    if (!o.gradescope.empty()) {
        const std::optional<CourseFile> course =
            o.config.empty() ? std::nullopt : std::optional<CourseFile>(load_course_file(o.config));
        write_file_atomically(o.gradescope, gradescope_text(report, course ? &*course : nullptr));
    }
    if (!o.report.empty()) {
        write_report_dir(o.report, report);
        // A child killed mid-write leaves NAME.tmpPID behind.
        remove_stale_temp_files(o.report);
        std::error_code ec;
        fs::remove(fs::path(o.report) / kIncompleteMarker, ec);
        out << "report written to " << o.report << "\n";
    }
}

ExitCode finish(const RunReport& report, const CommonOptions& o) { return finish(report, o, std::cout, colour_wanted(1)); }

ExitCode finish(const RunReport& report, const CommonOptions& o, std::ostream& out, bool colour) {
    // --repeat asks for render times: they are the verbose text's.
    write_text_report(out, report, colour, o.verbose || o.repeat > 1);
    write_outputs(report, o, out);
    return report.exit_code();
}

ShaderPair reference_shaders(const DataPaths& paths, Task task) {
    const std::string stem = (paths.shaders() / task_info(task).name).string();
    return {read_shader_file(stem + ".vert"), read_shader_file(stem + ".frag")};
}

std::vector<SuiteGroup> reference_groups(const DataPaths& paths, const std::vector<CaseFile>& cases) {
    std::map<Task, SuiteGroup> by_task;
    for (const auto& c : cases) {
        auto [it, inserted] = by_task.try_emplace(c.task);
        if (inserted) it->second.shaders = reference_shaders(paths, c.task);
        it->second.cases.push_back(&c);
    }
    std::vector<SuiteGroup> groups;
    for (auto& [task, g] : by_task) groups.push_back(std::move(g));
    return groups;
}

std::vector<CaseFile> cases_from_args(const DataPaths& paths, const std::vector<std::string>& files) {
    if (files.empty()) return load_cases(paths.cases());
    std::vector<CaseFile> out;
    for (const auto& f : files) {
        std::error_code ec;  // ENAMETOOLONG and friends: an input error, not an internal one
        const bool exists = fs::exists(f, ec);
        if (ec) throw InputError(fmt::format("{}: cannot read case file: {}", f, ec.message()));
        if (!exists) throw InputError(fmt::format("{}: no such case file", f));
        if (fs::is_directory(f)) {
            for (auto& c : load_cases(f, paths.cases())) out.push_back(std::move(c));
        } else {
            out.push_back(parse_case_file(f, paths.cases()));
        }
    }
    return out;
}

}  // namespace glint
