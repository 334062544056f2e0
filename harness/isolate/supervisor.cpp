#include "isolate/supervisor.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "util/error.hpp"
#include "util/json_dump.hpp"

// ASan reserves terabytes of address space for its shadow memory at start-up,
// so an RLIMIT_AS of a few GiB makes every later mmap fail ("Failed to mmap").
#if defined(__SANITIZE_ADDRESS__)
#define GLINT_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLINT_UNDER_ASAN 1
#endif
#endif

namespace glint {

bool address_space_limit_supported() {
#ifdef GLINT_UNDER_ASAN
    return false;
#else
    return true;
#endif
}

namespace {

void send_error(int fd, const char* event, const std::string& message) {
    send_progress(fd, dump_json(nlohmann::json{{"event", event}, {"message", message}}));
}

// The child must not outlive the parent (a kill -9 of glint would leave it
// rendering and writing PNGs), nor run long if the parent stops watching:
// the kernel kills it when the parent dies, and its own clock when the
// parent's deadline has long passed.
void bind_child_to_parent(pid_t parent, const IsolationLimits& limits) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(72);  // the parent died before the line above
    ::alarm(unsigned(std::min(std::ceil(limits.wall_backstop_s()) + 2.0, 1e6)));
    // The parent measures CPU time every 50 ms, and all of llvmpipe's threads
    // spinning can burn a second of it in that time: the kernel's limit stays
    // well clear of the parent's, which decides. (A SIGXCPU still reads as a timeout.)
    const rlim_t cpu = rlim_t(std::min(2.0 * std::ceil(limits.timeout_s) + 5.0, 1e7));
    const rlimit rl{cpu, cpu + 5};
    ::setrlimit(RLIMIT_CPU, &rl);
}

}  // namespace

std::string ChildOutcome::describe() const {
    switch (kind) {
        case Kind::exited: return fmt::format("exited with code {}", exit_code);
        case Kind::timed_out:
            return wall_backstop ? fmt::format("timed out after {:.0f} s of wall time (the backstop; {:.1f} s of CPU time used)",
                                               wall_s, cpu_s)
                                 : fmt::format("timed out (used its {:g} s of CPU time)", limit_s);
        case Kind::crashed: {
            const char* name = sigabbrev_np(signal);
            return exit_code != 0 && signal == 0 ? fmt::format("crashed (exit code {})", exit_code)
                                                 : fmt::format("crashed (signal {}, SIG{})", signal, name ? name : "?");
        }
    }
    return "?";
}

double process_cpu_seconds(int pid) {
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%d/stat", pid);
    FILE* f = std::fopen(path, "re");
    if (!f) return -1.0;
    char buf[1024];
    const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    buf[n] = 0;
    // The command name (field 2) may hold spaces and parentheses: count from its last ')'.
    const char* p = std::strrchr(buf, ')');
    if (!p) return -1.0;
    unsigned long long utime = 0, stime = 0;
    // After ')': state(3) ... utime is field 14, stime 15.
    if (std::sscanf(p + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu", &utime, &stime) != 2) return -1.0;
    static const double tick = double(::sysconf(_SC_CLK_TCK));
    return double(utime + stime) / tick;
}

void send_progress(int fd, const std::string& line) {
    if (fd < 0) return;
    std::string data = line + "\n";
    const char* p = data.data();
    size_t left = data.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        p += n;
        left -= size_t(n);
    }
}

ChildOutcome run_isolated(const std::function<int(int)>& body, const IsolationLimits& limits) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe() failed");
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork() failed");
    if (pid == 0) {
        ::close(fds[0]);
        bind_child_to_parent(parent, limits);
        if (limits.address_space_bytes && address_space_limit_supported()) {
            const rlimit rl{rlim_t(limits.address_space_bytes), rlim_t(limits.address_space_bytes)};
            ::setrlimit(RLIMIT_AS, &rl);
        }
        int code = 70;
        try {
            code = body(fds[1]);
        } catch (const std::bad_alloc&) {
            send_error(fds[1], "error", "out of memory (address-space limit)");
            code = 71;
        } catch (const OutputError& e) {
            // Not the shader's fault: the parent stops with an output error.
            send_error(fds[1], "output_error", e.what());
            code = 0;
        } catch (const std::exception& e) {
            send_error(fds[1], "error", e.what());
            code = 70;
        }
        std::cout.flush();
        std::fflush(nullptr);
        ::_exit(code);
    }
    ::close(fds[1]);

    ChildOutcome out;
    std::string buffer;
    bool timed_out = false;
    const auto wall_deadline = start + std::chrono::duration<double>(limits.wall_backstop_s());
    for (;;) {
        const auto now = std::chrono::steady_clock::now();
        const double cpu = process_cpu_seconds(pid);
        if (cpu >= 0) out.cpu_s = cpu;
        if (out.cpu_s >= limits.timeout_s || now >= wall_deadline) {
            timed_out = true;
            out.wall_backstop = out.cpu_s < limits.timeout_s;
            break;
        }
        // CPU time is sampled: often enough that a runaway child overshoots by little.
        pollfd pfd{fds[0], POLLIN, 0};
        const int r = ::poll(&pfd, 1, 50);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) continue;
        char chunk[4096];
        const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // the child closed its end: it is exiting
        buffer.append(chunk, size_t(n));
        for (size_t nl; (nl = buffer.find('\n')) != std::string::npos; buffer.erase(0, nl + 1))
            out.lines.push_back(buffer.substr(0, nl));
    }
    if (timed_out) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    ::close(fds[0]);
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.limit_s = limits.timeout_s;
    if (!timed_out && WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU) timed_out = true;  // its own backstop
    if (timed_out) {
        out.kind = ChildOutcome::Kind::timed_out;
        out.signal = SIGKILL;
    } else if (WIFSIGNALED(status)) {
        out.kind = ChildOutcome::Kind::crashed;
        out.signal = WTERMSIG(status);
    } else {
        out.exit_code = WEXITSTATUS(status);
        // 70/71: the child caught an exception or ran out of memory; glint's own codes are 0-4.
        out.kind = out.exit_code >= 70 ? ChildOutcome::Kind::crashed : ChildOutcome::Kind::exited;
    }
    return out;
}

}  // namespace glint
