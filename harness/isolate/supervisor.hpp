#pragma once
// Untrusted shaders run in a child process: an endless loop, a driver crash or
// a huge allocation in a student's shader becomes a verdict, never a hung or
// crashed harness. The child reports progress as lines on a pipe, so the
// parent knows what was learned before the end.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace glint {

struct IsolationLimits {
    // CPU seconds the whole child may use, all its threads together (llvmpipe's
    // and the judging threads): the work a shader costs, which load on the
    // machine does not stretch, so a verdict does not depend on what else runs.
    double timeout_s = 10.0;
    size_t address_space_bytes = size_t(8) << 30; // RLIMIT_AS; 0 = unlimited
    // The fixed part of the wall-clock backstop below: 30 s everywhere glint
    // runs a shader; a test of the backstop itself sets ~1 s so that it does not
    // hold a ctest slot for half a minute doing nothing.
    static constexpr double kDefaultBackstopSlack_s = 30.0;
    double backstop_slack_s = kDefaultBackstopSlack_s;
    // Wall time after which the child is killed whatever its CPU time says: one
    // that blocks, or is starved far beyond any ordinary load. Kept below glint
    // grade's per-process watchdog (2 x timeout + 60 s).
    double wall_backstop_s() const { return 2.0 * timeout_s + backstop_slack_s; }
};

struct ChildOutcome {
    enum class Kind { exited, timed_out, crashed } kind = Kind::exited;
    int exit_code = 0;       // when exited
    int signal = 0;          // when crashed (or the SIGKILL of a timeout)
    double wall_s = 0.0;
    double cpu_s = 0.0;      // the child's CPU time (for a worker: this job's), as last measured
    double limit_s = 0.0;    // when timed out: the CPU-time limit it ran past
    bool wall_backstop = false;  // when timed out: by the wall-clock backstop, not its CPU time
    std::vector<std::string> lines;  // everything the child wrote to its progress pipe
    // "timed out (used its 10 s of CPU time)", "crashed (signal 11, SIGSEGV)"; the
    // words of a CPU-time timeout name the limit, not a measured time, so the
    // same shader reads the same in every run.
    std::string describe() const;
};

// Runs `body(progress_fd)` in a forked child under `limits`. The child's
// return value is its exit code. The parent must not hold a GL context.
// The child dies with the parent (PR_SET_PDEATHSIG) and, as a backstop, by
// its own alarm shortly after the parent's deadline. An exception in the
// child is sent as {"event":"error"} (or "output_error" for an OutputError).
ChildOutcome run_isolated(const std::function<int(int progress_fd)>& body, const IsolationLimits& limits);

// False in a build under AddressSanitizer, whose shadow memory needs far more
// address space than any useful RLIMIT_AS: there --memory-limit is not applied.
bool address_space_limit_supported();

// The CPU time (user + system, every thread, the exited ones included) a
// process has used, from /proc/PID/stat; a negative value when it cannot be read.
double process_cpu_seconds(int pid);

// Writes one progress line (no newline inside) to the pipe; a no-op for fd < 0.
void send_progress(int fd, const std::string& line);

}  // namespace glint
