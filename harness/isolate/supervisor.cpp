#include "isolate/supervisor.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <fmt/format.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace glint {

std::string ChildOutcome::describe() const {
    switch (kind) {
        case Kind::exited: return fmt::format("exited with code {}", exit_code);
        case Kind::timed_out: return fmt::format("timed out after {:.1f} s", wall_s);
        case Kind::crashed: {
            const char* name = sigabbrev_np(signal);
            return exit_code != 0 && signal == 0 ? fmt::format("crashed (exit code {})", exit_code)
                                                 : fmt::format("crashed (signal {}, SIG{})", signal, name ? name : "?");
        }
    }
    return "?";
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
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork() failed");
    if (pid == 0) {
        ::close(fds[0]);
        if (limits.address_space_bytes) {
            const rlimit rl{rlim_t(limits.address_space_bytes), rlim_t(limits.address_space_bytes)};
            ::setrlimit(RLIMIT_AS, &rl);
        }
        int code = 70;
        try {
            code = body(fds[1]);
        } catch (const std::bad_alloc&) {
            send_progress(fds[1], "{\"event\":\"error\",\"message\":\"out of memory (address-space limit)\"}");
            code = 71;
        } catch (const std::exception& e) {
            send_progress(fds[1], std::string("{\"event\":\"error\",\"message\":\"") + e.what() + "\"}");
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
    const auto deadline = start + std::chrono::duration<double>(limits.timeout_s);
    for (;;) {
        const auto now = std::chrono::steady_clock::now();
        if (now >= deadline) {
            timed_out = true;
            break;
        }
        const int wait_ms = int(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count()) + 1;
        pollfd pfd{fds[0], POLLIN, 0};
        const int r = ::poll(&pfd, 1, wait_ms);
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
