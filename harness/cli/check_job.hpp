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

#include "cli/common_options.hpp"

namespace glint {

struct CheckArgs {
    CommonOptions common;
    std::string task, vert, frag, project, assets, submission, cross_check;
    std::string precision = "browser", convention = "shaderlab";
    std::vector<std::string> binds, params;
};

// check's options and positional arguments.
void add_check_options(CLI::App* cmd, CheckArgs& args);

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
    int finish(RunReport report, std::ostream& out, std::ostream& err, bool colour);

private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace glint
