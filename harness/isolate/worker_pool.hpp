#pragma once
// Long-lived isolated workers: a forked child that serves many jobs (shader
// pairs) one after another, so the fork, the EGL context and llvmpipe's
// warm-up are paid once per worker instead of once per job. Each job still has
// its own time and memory limit; a worker that crashes or overruns a job is
// killed and the next job gets a fresh worker (deqp-runner and piglit's batch
// mode do the same), so one hostile shader never takes its neighbours down.
//
// The jobs are whatever the caller prepared before the pool starts: a worker is
// a fork, so it sees them in its own copy of memory and the parent only sends
// their indices.
#include <atomic>
#include <cstddef>
#include <functional>

#include "isolate/supervisor.hpp"

namespace glint {

struct WorkerPoolOptions {
    int workers = 1;  // jobs running at once, each in its own worker
    // A worker is replaced after this many jobs even when all went well, so a
    // driver's caches cannot grow without bound over a whole class; 0: never.
    size_t jobs_per_worker = 64;
};

// Runs body(job, progress_fd) for every job in [0, count) in worker children.
// body's return value is the job's exit code; what it writes with
// send_progress comes back in the job's ChildOutcome::lines, and `done(job,
// outcome)` is called in the parent as each job ends (in completion order).
// limits(job) gives each job's wall time (counted from when the worker is
// handed the job) and address-space limit. An exception in body ends the job
// as crashed, like run_isolated. When `stop` becomes true, running jobs are
// killed and the jobs not yet started are left out. The parent must not hold
// a GL context.
void run_in_workers(size_t count, const std::function<IsolationLimits(size_t job)>& limits,
                    const std::function<int(size_t job, int progress_fd)>& body,
                    const std::function<void(size_t job, ChildOutcome outcome)>& done,
                    const WorkerPoolOptions& options = {}, const std::atomic<bool>* stop = nullptr);

}  // namespace glint
