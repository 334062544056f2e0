#include "crosscheck/chromium.hpp"

#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <fmt/format.h>

extern char** environ;

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The last lines of Chromium's stderr that are not its usual D-Bus noise.
std::string stderr_tail(const std::string& err) {
    std::istringstream in(err);
    std::vector<std::string> kept;
    for (std::string line; std::getline(in, line);)
        if (line.find("dbus") == std::string::npos && !line.empty()) kept.push_back(line);
    std::string out;
    for (size_t i = kept.size() > 6 ? kept.size() - 6 : 0; i < kept.size(); ++i) out += "\n  " + kept[i];
    return out;
}

}  // namespace

std::optional<fs::path> find_chromium() {
    if (const char* env = std::getenv("GLINT_CHROMIUM"); env && *env) {
        if (::access(env, X_OK) == 0) return fs::path(env);
        return std::nullopt;
    }
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');)
        for (const char* name : {"chromium", "chromium-browser"}) {
            const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
            if (::access(candidate.c_str(), X_OK) == 0) return candidate;
        }
    return std::nullopt;
}

namespace {

struct RunAs {
    bool change = false;  // root: drop to uid/gid before exec
    uid_t uid = 0;
    gid_t gid = 0;
    std::string name;
};

RunAs unprivileged_user() {
    RunAs r;
    r.uid = ::geteuid();
    r.gid = ::getegid();
    if (r.uid != 0) {
        const passwd* pw = ::getpwuid(r.uid);
        r.name = fmt::format("{} (uid {}, glint's own)", pw ? pw->pw_name : "?", r.uid);
        return r;
    }
    const passwd* pw = ::getpwnam("nobody");
    r.change = true;
    r.uid = pw ? pw->pw_uid : 65534;
    r.gid = pw ? pw->pw_gid : 65534;
    r.name = fmt::format("nobody (uid {})", r.uid);
    return r;
}

// In a forked child only: async-signal-safe calls.
bool drop_to(const RunAs& as) {
    if (!as.change) return true;
    const gid_t groups[1] = {as.gid};
    return ::setgroups(1, groups) == 0 && ::setgid(as.gid) == 0 && ::setuid(as.uid) == 0 && ::getuid() == as.uid;
}

// Chromium's Linux sandbox puts its renderer and GPU processes in new user,
// PID and network namespaces. Whether the kernel (and a container around
// glint) lets this user make them is asked of the kernel, as that user.
std::string sandbox_unavailable(const RunAs& as) {
    const pid_t pid = ::fork();
    if (pid < 0) return "cannot fork to probe for the sandbox";
    if (pid == 0) {
        if (!drop_to(as)) ::_exit(200);
        ::_exit(::unshare(CLONE_NEWUSER | CLONE_NEWPID | CLONE_NEWNET) == 0 ? 0 : (errno & 0x7f));
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
    if (WIFEXITED(status) && WEXITSTATUS(status) == 200) return fmt::format("cannot switch to {}", as.name);
    return fmt::format("the kernel does not let {} create the user, PID and network namespaces Chromium's sandbox "
                       "needs (unshare: {})",
                       as.name, WIFEXITED(status) ? std::strerror(WEXITSTATUS(status)) : "killed");
}

void hand_over(const fs::path& dir, const RunAs& as) {
    if (!as.change) return;
    std::error_code ec;
    if (::chown(dir.c_str(), as.uid, as.gid) != 0) throw std::runtime_error("cannot hand " + dir.string() + " to " + as.name);
    for (const auto& e : fs::recursive_directory_iterator(dir, ec))
        if (::lchown(e.path().c_str(), as.uid, as.gid) != 0)
            throw std::runtime_error("cannot hand " + e.path().string() + " to " + as.name);
}

ChromiumRun launch(const fs::path& chromium, const fs::path& page, const fs::path& scratch, double timeout_s,
                   const RunAs& as, bool sandbox) {
    ChromiumRun run;
    const fs::path profile = scratch / "chromium-profile";
    const std::string out_file = (scratch / "dom.html").string(), err_file = (scratch / "chromium.log").string();
    // Real WebGL 2 headless without a GPU, without touching the network or the
    // user's profile. --enable-unsafe-swiftshader: Chromium no longer falls
    // back to SwiftShader for WebGL on its own (it is a CPU renderer that runs
    // untrusted content); without the flag a GPU-less machine gets no WebGL
    // context at all, and SwiftShader is the second implementation this is for.
    std::vector<std::string> args{chromium.string(), "--headless=new"};
    if (!sandbox) args.push_back("--no-sandbox");
    for (const char* a : {"--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                          "--ignore-gpu-blocklist", "--force-device-scale-factor=1", "--no-first-run",
                          "--disable-background-networking", "--disable-component-update", "--disable-sync",
                          "--disable-extensions", "--disable-dev-shm-usage", "--mute-audio"})
        args.emplace_back(a);
    args.push_back("--user-data-dir=" + profile.string());
    args.push_back("--dump-dom");
    args.push_back("file://" + fs::absolute(page).string());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_storage;
    for (char** e = environ; *e; ++e) {
        const std::string_view v(*e);
        if (v.starts_with("HOME=") || v.starts_with("XDG_CONFIG_HOME=") || v.starts_with("XDG_CACHE_HOME=")) continue;
        env_storage.emplace_back(v);
    }
    for (const char* key : {"HOME=", "XDG_CONFIG_HOME=", "XDG_CACHE_HOME="}) env_storage.push_back(key + profile.string());
    std::vector<char*> envp;
    for (auto& e : env_storage) envp.push_back(e.data());
    envp.push_back(nullptr);

    // The output files are opened by glint's own user, before the switch, so the
    // browser's user never needs a path glint reads back.
    const int in_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const int out_fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int err_fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0) {
        for (int fd : {in_fd, out_fd, err_fd})
            if (fd >= 0) ::close(fd);
        run.error = fmt::format("cannot open {} or {}: {}", out_file, err_file, std::strerror(errno));
        return run;
    }
    int status_pipe[2];  // the child's errno if exec (or the switch of user) fails
    if (::pipe2(status_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe() failed");
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork() failed");
    if (pid == 0) {
        ::setpgid(0, 0);  // its own group: a timeout kills the browser's every process
        ::dup2(in_fd, 0);
        ::dup2(out_fd, 1);
        ::dup2(err_fd, 2);
        int err = 0;
        if (!drop_to(as)) err = errno ? errno : EPERM;
        // After the switch of user, which clears it: the browser dies with glint.
        if (!err) ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (!err) ::execve(argv[0], argv.data(), envp.data());
        if (!err) err = errno;
        [[maybe_unused]] const ssize_t n = ::write(status_pipe[1], &err, sizeof err);
        ::_exit(127);
    }
    ::setpgid(pid, pid);  // also here, so the kill below cannot race the child's own call
    for (int fd : {in_fd, out_fd, err_fd, status_pipe[1]}) ::close(fd);
    int exec_errno = 0;
    ssize_t got;
    while ((got = ::read(status_pipe[0], &exec_errno, sizeof exec_errno)) < 0 && errno == EINTR) {}
    ::close(status_pipe[0]);
    int status = 0;
    if (got == ssize_t(sizeof exec_errno)) {
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
        run.error = fmt::format("cannot start {} as {}: {}", chromium.string(), as.name, std::strerror(exec_errno));
        return run;
    }
    for (;;) {
        const pid_t w = ::waitpid(pid, &status, WNOHANG);
        if (w == pid || (w < 0 && errno != EINTR)) break;
        run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (run.wall_s > timeout_s) {
            run.timed_out = true;
            ::kill(-pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(-pid, SIGKILL);  // helpers (GPU, renderer processes) that outlived the browser
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string err = read_all(err_file);
    if (run.timed_out) {
        run.error = fmt::format("Chromium did not finish within {:g} s{}", timeout_s, stderr_tail(err));
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        run.error = WIFEXITED(status) ? fmt::format("Chromium exited with status {}{}", WEXITSTATUS(status), stderr_tail(err))
                                      : fmt::format("Chromium was killed by signal {}{}", WTERMSIG(status), stderr_tail(err));
        // Chromium's own words when its sandbox cannot start ("No usable sandbox!").
        if (err.find("sandbox") != std::string::npos || err.find("Sandbox") != std::string::npos) {
            std::istringstream lines(err);
            for (std::string line; std::getline(lines, line);)
                if (line.find("andbox") != std::string::npos) {
                    run.no_sandbox = line.substr(0, 300);
                    break;
                }
        }
    } else {
        run.dom = read_all(out_file);
        run.ok = true;
    }
    return run;
}

}  // namespace

ChromiumRun dump_dom(const fs::path& chromium, const fs::path& page, const fs::path& scratch, double timeout_s) {
    const RunAs as = unprivileged_user();
    fs::create_directories(scratch / "chromium-profile");
    hand_over(scratch, as);
    std::string no_sandbox = sandbox_unavailable(as);
    ChromiumRun run = launch(chromium, page, scratch, timeout_s, as, no_sandbox.empty());
    if (!run.ok && !run.timed_out && no_sandbox.empty() && !run.no_sandbox.empty()) {
        // The probe passed but Chromium's sandbox still did not start (a seccomp
        // policy, a missing helper): once more without, and the report says so.
        no_sandbox = "Chromium's sandbox did not start: " + run.no_sandbox;
        const double spent = run.wall_s;
        run = launch(chromium, page, scratch, std::max(1.0, timeout_s - spent), as, false);
        run.wall_s += spent;
    }
    run.no_sandbox = no_sandbox;
    run.user = as.name;
    return run;
}

}  // namespace glint
