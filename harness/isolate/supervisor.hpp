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
    double timeout_s = 10.0;                      // wall time for the whole child
    size_t address_space_bytes = size_t(8) << 30; // RLIMIT_AS; 0 = unlimited
};

struct ChildOutcome {
    enum class Kind { exited, timed_out, crashed } kind = Kind::exited;
    int exit_code = 0;       // when exited
    int signal = 0;          // when crashed (or the SIGKILL of a timeout)
    double wall_s = 0.0;
    std::vector<std::string> lines;  // everything the child wrote to its progress pipe
    std::string describe() const;    // "timed out after 10.0 s", "crashed (signal 11, SIGSEGV)"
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

// Writes one progress line (no newline inside) to the pipe; a no-op for fd < 0.
void send_progress(int fd, const std::string& line);

}  // namespace glint
