#pragma once
// Runs groups of cases, each group against one shader pair that is compiled
// once, on one GL context per process, into one report. Isolated, each group
// runs in its own child process under a time and memory limit.
#include <vector>

#include "case/case_file.hpp"
#include "isolate/supervisor.hpp"
#include "report/run_report.hpp"
#include "run/case_runner.hpp"

namespace glint {

struct SuiteGroup {
    ShaderPair shaders;
    BindOverrides binds;
    ShaderOptions options;  // convention, precision
    std::vector<const CaseFile*> cases;
};

// In this process. Throws InputError for an unbindable shader input.
RunReport run_suite(const std::vector<SuiteGroup>& groups, const RunOptions& options);

// Each group in a child process; a hang or a crash becomes the verdict of the
// case it happened in. Input errors in a child come back as InputError.
RunReport run_suite_isolated(const std::vector<SuiteGroup>& groups, const RunOptions& options,
                             const IsolationLimits& limits);

}  // namespace glint
