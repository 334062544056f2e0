#include "isolate/worker_pool.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace glint {
namespace {

using Clock = std::chrono::steady_clock;

// Ends a job on the progress pipe. Control characters never start a line of
// JSON (the serialiser escapes them), so a body's lines cannot look like it.
constexpr const char* kDoneMarker = "\x1fglint-worker-done ";

struct Worker {
    pid_t pid = -1;
    int command_fd = -1;   // parent -> worker: job indices, one a line
    int progress_fd = -1;  // worker -> parent: the body's lines, then the done marker
    size_t served = 0;
    std::optional<size_t> job;
    Clock::time_point start, deadline;  // deadline: the wall-clock backstop
    double cpu_start = 0.0, cpu_limit = 0.0;  // the worker's CPU time when handed the job; the job's budget
    double cpu_used = 0.0;
    ChildOutcome outcome;
    std::string buffer;
    bool alive() const { return pid > 0; }
};

bool read_line(int fd, std::string& line) {
    line.clear();
    char c;
    for (;;) {
        const ssize_t n = ::read(fd, &c, 1);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        if (c == '\n') return true;
        line.push_back(c);
    }
}

void set_address_space(size_t bytes) {
    // Under ASan the shadow memory alone is larger than any useful limit (see supervisor.hpp).
    if (!address_space_limit_supported()) return;
    rlimit rl{};
    ::getrlimit(RLIMIT_AS, &rl);
    // Only the soft limit moves, so the next job may raise it again (up to the hard one).
    rl.rlim_cur = bytes ? std::min<rlim_t>(rlim_t(bytes), rl.rlim_max) : rl.rlim_max;
    ::setrlimit(RLIMIT_AS, &rl);
}

[[noreturn]] void worker_main(int command_fd, int progress_fd,
                              const std::function<IsolationLimits(size_t)>& limits,
                              const std::function<int(size_t, int)>& body) {
    // A worker outlives nothing: if glint dies, so do its workers.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    std::string line;
    while (read_line(command_fd, line)) {
        const size_t job = std::stoull(line);
        set_address_space(limits(job).address_space_bytes);
        int code = 70;
        try {
            code = body(job, progress_fd);
        } catch (const std::bad_alloc&) {
            send_progress(progress_fd, "{\"event\":\"error\",\"message\":\"out of memory (address-space limit)\"}");
            std::fflush(nullptr);
            ::_exit(71);  // the heap may be in any state: this worker is done
        } catch (const std::exception& e) {
            send_progress(progress_fd, std::string("{\"event\":\"error\",\"message\":\"") + e.what() + "\"}");
            std::fflush(nullptr);
            ::_exit(70);
        }
        std::cout.flush();
        std::fflush(nullptr);
        send_progress(progress_fd, kDoneMarker + std::to_string(code));
    }
    ::_exit(0);
}

void close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

void start_worker(Worker& w, std::vector<Worker>& all, const std::function<IsolationLimits(size_t)>& limits,
                  const std::function<int(size_t, int)>& body) {
    int command[2], progress[2];
    if (::pipe(command) != 0) throw std::runtime_error("pipe() failed");
    if (::pipe(progress) != 0) {
        ::close(command[0]);
        ::close(command[1]);
        throw std::runtime_error("pipe() failed");
    }
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork() failed");
    if (pid == 0) {
        // The other workers' pipe ends would keep their command pipes open past the parent's close.
        for (Worker& other : all) {
            close_fd(other.command_fd);
            close_fd(other.progress_fd);
        }
        ::close(command[1]);
        ::close(progress[0]);
        worker_main(command[0], progress[1], limits, body);
    }
    ::close(command[0]);
    ::close(progress[1]);
    w = Worker{};
    w.pid = pid;
    w.command_fd = command[1];
    w.progress_fd = progress[0];
}

// Reaps a worker that closed its pipe or was killed; returns its wait status.
int reap(Worker& w) {
    close_fd(w.command_fd);
    close_fd(w.progress_fd);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {}
    w.pid = -1;
    return status;
}

bool hand_job(Worker& w, size_t job, const IsolationLimits& limits) {
    // An idle worker blocks on its command pipe, so its CPU time stands still until the write.
    const double cpu = process_cpu_seconds(w.pid);
    const std::string line = std::to_string(job) + "\n";
    const ssize_t n = ::write(w.command_fd, line.data(), line.size());
    if (n != ssize_t(line.size())) return false;
    w.job = job;
    w.start = Clock::now();
    w.deadline = w.start +
                 std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.wall_backstop_s()));
    w.cpu_start = cpu < 0 ? 0.0 : cpu;
    w.cpu_limit = limits.timeout_s;
    w.cpu_used = 0.0;
    w.outcome = ChildOutcome{};
    w.buffer.clear();
    ++w.served;
    return true;
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// SIGPIPE would end glint when it hands a job to a worker that just died; the
// failed write says the same without the signal.
struct IgnoreSigpipe {
    struct sigaction old{};
    IgnoreSigpipe() {
        struct sigaction sa{};
        sa.sa_handler = SIG_IGN;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGPIPE, &sa, &old);
    }
    ~IgnoreSigpipe() { ::sigaction(SIGPIPE, &old, nullptr); }
};

}  // namespace

void run_in_workers(size_t count, const std::function<IsolationLimits(size_t)>& limits,
                    const std::function<int(size_t, int)>& body,
                    const std::function<void(size_t, ChildOutcome)>& done, const WorkerPoolOptions& options,
                    const std::atomic<bool>* stop) {
    IgnoreSigpipe sigpipe;
    std::vector<Worker> workers(size_t(std::max(1, options.workers)));
    size_t next = 0;
    const auto stopping = [&] { return stop && stop->load(); };

    const auto finish = [&](Worker& w, ChildOutcome outcome) {
        const size_t job = *w.job;
        w.job.reset();
        outcome.wall_s = seconds_since(w.start);
        outcome.cpu_s = w.cpu_used;
        outcome.limit_s = w.cpu_limit;
        outcome.lines = std::move(w.outcome.lines);
        done(job, std::move(outcome));
    };
    // The worker is gone mid-job (crashed, or killed after its time ran out).
    const auto lost = [&](Worker& w, bool timed_out, bool by_wall = false) {
        const int status = reap(w);
        ChildOutcome o;
        o.wall_backstop = by_wall;
        if (timed_out) {
            o.kind = ChildOutcome::Kind::timed_out;
            o.signal = SIGKILL;
        } else {
            o.kind = ChildOutcome::Kind::crashed;
            if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
            else o.exit_code = WEXITSTATUS(status);
        }
        finish(w, std::move(o));
    };

    for (;;) {
        if (stopping()) break;
        for (Worker& w : workers) {
            while (!w.job && next < count && !stopping()) {
                if (w.alive() && options.jobs_per_worker && w.served >= options.jobs_per_worker) reap(w);
                if (!w.alive()) start_worker(w, workers, limits, body);
                if (hand_job(w, next, limits(next))) {
                    ++next;
                } else {
                    reap(w);  // it died between jobs: the job goes to a fresh one
                }
            }
        }
        std::vector<pollfd> fds;
        std::vector<Worker*> busy;
        // CPU time is sampled this often while a job runs; `stop` is checked at least every 250 ms.
        auto wait = std::chrono::milliseconds(250);
        for (Worker& w : workers) {
            if (!w.job) continue;
            fds.push_back({w.progress_fd, POLLIN, 0});
            busy.push_back(&w);
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(w.deadline - Clock::now());
            wait = std::max(std::chrono::milliseconds(0),
                            std::min({wait, left + std::chrono::milliseconds(1), std::chrono::milliseconds(50)}));
        }
        if (busy.empty()) break;
        const int r = ::poll(fds.data(), fds.size(), int(wait.count()));
        if (r < 0 && errno != EINTR) throw std::runtime_error("poll() failed");
        for (size_t k = 0; k < busy.size(); ++k) {
            Worker& w = *busy[k];
            if (r > 0 && (fds[k].revents & (POLLIN | POLLHUP | POLLERR))) {
                char chunk[4096];
                const ssize_t n = ::read(w.progress_fd, chunk, sizeof chunk);
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0) {
                    lost(w, false);
                    continue;
                }
                w.buffer.append(chunk, size_t(n));
                for (size_t nl; w.job && (nl = w.buffer.find('\n')) != std::string::npos; w.buffer.erase(0, nl + 1)) {
                    const std::string line = w.buffer.substr(0, nl);
                    if (line.rfind(kDoneMarker, 0) == 0) {
                        ChildOutcome o;
                        o.exit_code = std::stoi(line.substr(std::string(kDoneMarker).size()));
                        finish(w, std::move(o));
                    } else {
                        w.outcome.lines.push_back(line);
                    }
                }
                if (!w.job) w.buffer.clear();
            }
            if (!w.job) continue;
            if (const double cpu = process_cpu_seconds(w.pid); cpu >= 0) w.cpu_used = cpu - w.cpu_start;
            const bool out_of_cpu = w.cpu_used >= w.cpu_limit;
            if (out_of_cpu || Clock::now() >= w.deadline) {
                ::kill(w.pid, SIGKILL);
                lost(w, true, !out_of_cpu);
            }
        }
    }
    for (Worker& w : workers) {
        if (!w.alive()) continue;
        if (w.job) ::kill(w.pid, SIGKILL);  // stopped: what it was running is left out
        reap(w);                            // idle: the closed command pipe ends it
    }
}

}  // namespace glint
