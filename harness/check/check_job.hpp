#pragma once
// One `glint check`, split where the GL work happens: everything read and
// decided before it (the cases, the shader pair, the bindings, a project's
// scene), and the report assembled after it. `glint check` runs one; a batch
// (`glint batch`, `glint grade`) prepares many and runs all their GL work in
// shared workers.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check/check_args.hpp"
#include "outcome/exit_code.hpp"
#include "outcome/run_report.hpp"
#include "run/suite_runner.hpp"

namespace glint {

class CheckJob {
public:
    // Reads the shaders, cases and project; throws InputError on bad input.
    explicit CheckJob(const CheckArgs& args);
    ~CheckJob();
    CheckJob(const CheckJob&) = delete;
    CheckJob& operator=(const CheckJob&) = delete;

    // The GL work: the shader pair's group with the cases it runs, the run's
    // options and limits. Points into this object, which must outlive it.
    SuiteJob suite() const;
    const CommonOptions& common() const;
    // The --project file, "" without one: input errors about its uniforms name it.
    std::string project_file() const;

    // The whole check's report from what the GL work produced: text to `out`
    // (warnings to `err`), --json, --report, --junit, --gradescope written;
    // returns the exit code.
    ExitCode finish(RunReport report, std::ostream& out, std::ostream& err, bool colour);

private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace glint
