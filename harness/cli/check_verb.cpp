// glint check --task T VERT FRAG | --project FILE: a student's shader pair
// against every case of a task (and, for a ShaderLabWeb project, its own scene).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "check/check_job.hpp"
#include "cli/verbs.hpp"
#include "report/gradescope_report.hpp"
#include "report/text_report.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {

namespace {

ExitCode run_check(const CheckArgs& a) {
    CheckJob job(a);
    const SuiteJob suite = job.suite();
    RunReport report;
    try {
        report = a.common.no_isolation ? run_suite(suite.groups, suite.options)
                                       : run_suite_isolated(suite.groups, suite.options, suite.limits);
    } catch (const InputError& e) {
        // A binding error under --project is about the project's uniforms: name it.
        const std::string what = e.what(), project = job.project_file();
        if (project.empty() || what.rfind(project, 0) == 0) throw;
        throw InputError(fmt::format("{}: {}", project, what));
    }
    return job.finish(std::move(report), std::cout, std::cerr, colour_wanted(1));
}

}  // namespace

Verb add_check_verb(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    auto* cmd = app.add_subcommand("check", "Check a student's shader pair against every case of a task");
    add_check_options(cmd, *args);
    return {cmd, [args] {
                // An autograder reads results.json whatever happened: an input error
                // (no shaders in the folder, an unbindable uniform) is written there too.
                try {
                    return run_check(*args);
                } catch (const InputError& e) {
                    if (!args->common.gradescope.empty()) {
                        // Scored by the course file when it is readable (it may be the input error itself).
                        std::optional<CourseFile> course;
                        try {
                            if (!args->common.config.empty()) {
                                course = load_course_file(args->common.config);
                                check_course_task(*course, args->task);
                            }
                        } catch (const InputError&) {
                            course.reset();
                        }
                        write_file_atomically(args->common.gradescope,
                                              gradescope_input_error_text("check", args->task, e.what(),
                                                                          course ? &*course : nullptr));
                    }
                    throw;
                }
            }};
}

}  // namespace glint
