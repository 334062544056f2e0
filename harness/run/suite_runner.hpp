#pragma once
// Runs groups of cases, each group against one shader pair that is compiled
// once, on one GL context per process, into one report. Isolated, each group
// runs in its own child process under a time and memory limit.
#include <atomic>
#include <functional>
#include <vector>

#include "case/case_file.hpp"
#include "isolate/supervisor.hpp"
#include "isolate/worker_pool.hpp"
#include "outcome/run_report.hpp"
#include "run/case_runner.hpp"

namespace glint {

struct SuiteGroup {
    ShaderPair shaders;
    BindOverrides binds;
    ShaderOptions options;  // convention, precision
    std::vector<const CaseFile*> cases;
};

// A group whose cases were just judged, as RunOptions::after_failing_group
// sees it: in the process that judged them, with the GL context's renderer and
// each case's memoised reference, so that edited pairs can be rendered and
// judged against exactly what the student's pair was judged against.
struct GroupRun {
    const SuiteGroup& group;
    const ShaderUnderTest& shader;
    const std::vector<CaseOutcome>& outcomes;  // parallel to group.cases
    std::vector<JudgeMemo>& memos;             // parallel to group.cases
    GlRenderer& renderer;
    const RunOptions& options;  // the options the cases ran with
    // The group's diagnosis, as the report's (run_diagnosis): the search tries
    // the edits it names first, and never computes one of its own.
    const std::optional<Diagnosis>& diagnosis;
    // This process's CPU seconds when the group started: a long-lived worker's
    // CPU limit is counted from there (isolate/worker_pool.cpp).
    double cpu_at_start_s = 0.0;
};

// This process's CPU time (all threads), seconds.
double process_cpu_now();

// In this process. Throws InputError for an unbindable shader input.
RunReport run_suite(const std::vector<SuiteGroup>& groups, const RunOptions& options);

// Each group in a child process; a hang or a crash becomes the verdict of the
// case it happened in. Input errors in a child come back as InputError.
RunReport run_suite_isolated(const std::vector<SuiteGroup>& groups, const RunOptions& options,
                             const IsolationLimits& limits);

// One of many independent runs (a check in a batch, a submission of a class).
struct SuiteJob {
    std::vector<SuiteGroup> groups;
    RunOptions options;
    IsolationLimits limits;  // for each group
};
struct SuiteResult {
    RunReport report;
    std::string input_error;  // set when a child found an input it cannot bind; the report is then empty
};

// Every group of every job in long-lived workers (worker_pool.hpp): a group
// that hangs or crashes gets the verdict run_suite_isolated gives it, and the
// groups after it a fresh worker. `done(job, result)` is called in this process
// as each job's last group ends.
void run_suites_in_workers(const std::vector<SuiteJob>& jobs, const WorkerPoolOptions& pool,
                           const std::function<void(size_t job, SuiteResult result)>& done,
                           const std::atomic<bool>* stop = nullptr);

}  // namespace glint
