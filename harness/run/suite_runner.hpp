#pragma once
// Runs groups of cases, each group against one shader pair that is compiled
// once, on one GL context per process, into one report.
#include <vector>

#include "case/case_file.hpp"
#include "report/run_report.hpp"
#include "run/case_runner.hpp"

namespace glint {

struct SuiteGroup {
    ShaderPair shaders;
    BindOverrides binds;
    std::vector<const CaseFile*> cases;
};

RunReport run_suite(const std::vector<SuiteGroup>& groups, const RunOptions& options);

}  // namespace glint
