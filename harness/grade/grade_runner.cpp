#include "grade/grade_runner.hpp"

#include "outcome/exit_code.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace glint {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string read_prefix(const fs::path& file, size_t limit) {
    std::ifstream in(file, std::ios::binary);
    std::string out(limit, '\0');
    in.read(out.data(), std::streamsize(limit));
    out.resize(size_t(in.gcount()));
    return out;
}

}  // namespace

std::optional<nlohmann::json> read_check_report(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    auto j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    return j;
}

namespace {

struct Running {
    size_t index;
    pid_t pid;
    Clock::time_point start;
    bool killed = false;
};

// Starts `glint check` for one submission in its own process group, in the
// submission's folder, stdout and stderr into OUT/output.txt, stdin from /dev/null.
pid_t spawn_check(const Submission& s, const GradeOptions& o, const fs::path& out) {
    const std::vector<std::string> args = check_arguments(s, o);
    std::vector<char*> argv;
    std::string argv0 = "glint";
    argv.push_back(argv0.data());
    std::vector<std::string> storage(args.begin(), args.end());
    for (auto& a : storage) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string output = (out / "output.txt").string();
    const std::string dir = fs::absolute(s.dir).string();
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());

    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGHUP, SIGCHLD}) sigaddset(&defaults, sig);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

    const std::string exe = o.executable.string();
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, exe.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", exe, std::strerror(rc)));
    return pid;
}

}  // namespace

std::vector<std::string> check_arguments(const Submission& s, const GradeOptions& o) {
    const fs::path out = fs::absolute(o.out_dir / s.name);
    // The check finds the files itself, as the autograder's does: one reading
    // of the folder that follows no link, however the files are nested, and
    // no file name that could be taken for an option.
    std::vector<std::string> a{"check", "--task", o.task, "--submission", "."};
    a.insert(a.end(), {"--json", (out / "check.json").string(), "--report", (out / "report").string(), "--images",
                       o.images, "--timeout", fmt::format("{}", o.timeout_s)});
    a.insert(a.end(), o.extra.begin(), o.extra.end());
    return a;
}

// A fresh OUT/<submission>/; an invalid submission's result right away.
std::optional<GradeResult> start_submission(const Submission& s, const GradeOptions& o) {
    const fs::path out = o.out_dir / s.name;
    std::error_code ec;
    fs::remove_all(out, ec);  // nothing stale from an earlier run
    fs::create_directories(out);
    if (s.kind != Submission::Kind::invalid) return std::nullopt;
    std::ofstream(out / "output.txt") << "glint grade: " << s.problem << "\n";
    return invalid_submission(s);
}

std::vector<GradeResult> grade_submissions(const std::vector<Submission>& subs, const GradeOptions& o,
                                           const std::function<void(const GradeProgress&)>& progress,
                                           const std::atomic<bool>* stop) {
    const auto t0 = Clock::now();
    const double watchdog = o.watchdog_s > 0 ? o.watchdog_s : 2.0 * o.timeout_s + 60.0;
    std::vector<std::optional<GradeResult>> results(subs.size());
    std::vector<Running> running;
    size_t next = 0, done = 0;
    auto last_report = Clock::time_point{};

    const auto report = [&](bool force) {
        const auto now = Clock::now();
        if (!progress || (!force && now - last_report < std::chrono::milliseconds(250))) return;
        last_report = now;
        GradeProgress p{done, subs.size(), {}, std::chrono::duration<double>(now - t0).count()};
        for (const auto& r : running) p.running.push_back(subs[r.index].name);
        progress(p);
    };
    const auto stopping = [&] { return stop && stop->load(); };

    while ((next < subs.size() || !running.empty()) && !stopping()) {
        while (next < subs.size() && running.size() < size_t(std::max(1, o.jobs)) && !stopping()) {
            const size_t i = next++;
            const Submission& s = subs[i];
            const fs::path out = o.out_dir / s.name;
            if ((results[i] = start_submission(s, o))) {
                ++done;
                continue;
            }
            try {
                running.push_back({i, spawn_check(s, o, out), Clock::now()});
            } catch (const std::exception& e) {
                CheckExit failed;
                failed.code = exit_status(ExitCode::internal);
                results[i] = classify_check(s, failed, std::nullopt, std::string("glint: ") + e.what());
                ++done;
            }
            report(true);
        }
        bool changed = false;
        for (size_t k = 0; k < running.size();) {
            Running& r = running[k];
            // Look without reaping: while the leader is a zombie its group id cannot be reused,
            // so killing the group (whatever the check left behind) hits only its own processes.
            siginfo_t info{};
            const int w = ::waitid(P_PID, id_t(r.pid), &info, WEXITED | WNOHANG | WNOWAIT);
            if (w < 0 && errno == EINTR) continue;
            const double age = std::chrono::duration<double>(Clock::now() - r.start).count();
            if (w == 0 && info.si_pid == 0) {
                if (age > watchdog && !r.killed) {
                    ::kill(-r.pid, SIGKILL);
                    r.killed = true;
                }
                ++k;
                continue;
            }
            ::kill(-r.pid, SIGKILL);
            int status = 0;
            pid_t got;
            while ((got = ::waitpid(r.pid, &status, 0)) < 0 && errno == EINTR) {}
            const Submission& s = subs[r.index];
            CheckExit exit;
            if (r.killed) {
                exit.kind = CheckExit::Kind::watchdog;
                exit.limit_s = watchdog;
            } else if (got > 0 && WIFSIGNALED(status)) {
                exit.kind = CheckExit::Kind::signalled;
                exit.signal = WTERMSIG(status);
            } else {
                exit.code = got > 0 ? WEXITSTATUS(status) : exit_status(ExitCode::internal);
            }
            const fs::path out = o.out_dir / s.name;
            GradeResult g = classify_check(s, exit, read_check_report(out / "check.json"),
                                           read_prefix(out / "output.txt", 1 << 20));
            g.wall_s = age;
            results[r.index] = std::move(g);
            ++done;
            running.erase(running.begin() + std::ptrdiff_t(k));
            changed = true;
        }
        report(changed);
        if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (stopping()) {
        for (const auto& r : running) ::kill(-r.pid, SIGKILL);
        for (const auto& r : running) {
            int status = 0;
            while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {}
        }
    }
    std::vector<GradeResult> out;
    for (auto& r : results)
        if (r) out.push_back(std::move(*r));
    return out;
}

}  // namespace glint
