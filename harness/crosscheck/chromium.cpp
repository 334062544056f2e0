#include "crosscheck/chromium.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <fmt/format.h>
#include <grp.h>
#include <poll.h>
#include <pwd.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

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

struct RunAsUser {
    bool change = false;  // root: drop to uid/gid before exec
    uid_t uid = 0;
    gid_t gid = 0;
    std::string name;
};

RunAsUser unprivileged_user() {
    RunAsUser r;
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
bool drop_to(const RunAsUser& as) {
    if (!as.change) return true;
    const gid_t groups[1] = {as.gid};
    return ::setgroups(1, groups) == 0 && ::setgid(as.gid) == 0 && ::setuid(as.uid) == 0 && ::getuid() == as.uid;
}

// Chromium's Linux sandbox puts its renderer and GPU processes in new user,
// PID and network namespaces. Whether the kernel (and a container around
// glint) lets this user make them is asked of the kernel, as that user.
std::string sandbox_unavailable(const RunAsUser& as) {
    const pid_t pid = ::fork();
    if (pid < 0) return "cannot fork to probe for the sandbox";
    if (pid == 0) {
        if (!drop_to(as)) ::_exit(200);
        ::_exit(::unshare(CLONE_NEWUSER | CLONE_NEWPID | CLONE_NEWNET) == 0 ? 0 : (errno & 0x7f));
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
    if (WIFEXITED(status) && WEXITSTATUS(status) == 200) return fmt::format("cannot switch to {}", as.name);
    return fmt::format("the kernel does not let {} create the user, PID and network namespaces Chromium's sandbox "
                       "needs (unshare: {})",
                       as.name, WIFEXITED(status) ? std::strerror(WEXITSTATUS(status)) : "killed");
}

void hand_over(const fs::path& dir, const RunAsUser& as) {
    if (!as.change) return;
    std::error_code ec;
    if (::chown(dir.c_str(), as.uid, as.gid) != 0)
        throw std::runtime_error("cannot hand " + dir.string() + " to " + as.name);
    for (const auto& e : fs::recursive_directory_iterator(dir, ec))
        if (::lchown(e.path().c_str(), as.uid, as.gid) != 0)
            throw std::runtime_error("cannot hand " + e.path().string() + " to " + as.name);
}

// The first page: it creates a WebGL 2 context at once, so the GPU process
// (ANGLE, SwiftShader) starts while glint still runs the check. A file, like
// the cross-check's pages, so that their navigation stays in its renderer.
constexpr const char* kWarmPage =
    "<!DOCTYPE html><meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src "
    "'unsafe-inline'\"><script>document.createElement('canvas').getContext('webgl2')</script>";

// Real WebGL 2 headless without a GPU, without touching the network or the
// user's profile. --enable-unsafe-swiftshader: Chromium no longer falls back to
// SwiftShader for WebGL on its own (it is a CPU renderer that runs untrusted
// content); without the flag a GPU-less machine gets no WebGL context at all,
// and SwiftShader is the second implementation this is for.
std::vector<std::string> chromium_args(const fs::path& chromium, const fs::path& profile, bool sandbox) {
    std::vector<std::string> args{chromium.string(), "--headless=new"};
    if (!sandbox) args.emplace_back("--no-sandbox");
    for (const char* a : {"--remote-debugging-pipe", "--use-gl=angle", "--use-angle=swiftshader",
                          "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist", "--force-device-scale-factor=1",
                          "--no-first-run", "--disable-background-networking", "--disable-component-update",
                          "--disable-sync", "--disable-extensions", "--disable-dev-shm-usage", "--mute-audio"})
        args.emplace_back(a);
    args.push_back("--user-data-dir=" + profile.string());
    args.push_back("file://" + (profile.parent_path() / "warm.html").string());
    return args;
}

// glint's environment with the browser's home and caches in its profile.
std::vector<std::string> chromium_env(const fs::path& profile) {
    std::vector<std::string> env_storage;
    for (char** e = environ; *e; ++e) {
        const std::string_view v(*e);
        if (v.starts_with("HOME=") || v.starts_with("XDG_CONFIG_HOME=") || v.starts_with("XDG_CACHE_HOME=")) continue;
        env_storage.emplace_back(v);
    }
    for (const char* key : {"HOME=", "XDG_CONFIG_HOME=", "XDG_CACHE_HOME="})
        env_storage.push_back(key + profile.string());
    return env_storage;
}

// A browser that closed its pipe is given a second to exit, so its status can be said.
constexpr int kExitPolls = 20;
constexpr auto kExitPoll = std::chrono::milliseconds(50);
constexpr size_t kQuotedLogLine = 300;  // of Chromium's own words on its sandbox
constexpr int kExecFailed = 127;        // the shell's status for a command that could not run

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Writes all of `bytes`, with SIGPIPE held back: a browser that died must be
// an error here, not the end of glint.
bool write_all(int fd, const std::string& bytes) {
    sigset_t pipe_only, old;
    sigemptyset(&pipe_only);
    sigaddset(&pipe_only, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_only, &old);
    size_t done = 0;
    bool ok = true;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ok = false;
            break;
        }
        done += size_t(n);
    }
    if (!ok) {
        const timespec zero{0, 0};
        while (sigtimedwait(&pipe_only, nullptr, &zero) > 0) {
        }  // the SIGPIPE this write raised
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    return ok;
}

}  // namespace

struct ChromiumBrowser::RunAs : RunAsUser {};

ChromiumBrowser::ChromiumBrowser(const fs::path& chromium) : chromium_(chromium), owner_(::getpid()) {
    as_ = std::make_unique<RunAs>(RunAs{unprivileged_user()});
    user_ = as_->name;
    std::string t = (fs::temp_directory_path() / "glint-chromium-XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("cannot create a temporary directory " + t);
    scratch_ = t;
    fs::create_directories(scratch_ / "profile");
    hand_over(scratch_, *as_);
    put_file("warm.html", kWarmPage);
    no_sandbox_ = sandbox_unavailable(*as_);
    started_ = now_s();
    spawn(no_sandbox_.empty());
}

ChromiumBrowser::~ChromiumBrowser() {
    if (::getpid() != owner_) return;  // a forked child of glint's: the browser is its parent's
    if (connected()) {
        // Asked to close, it flushes nothing glint needs; the kill below ends what stays.
        write_all(to_browser_, std::string(R"({"id":0,"method":"Browser.close"})") + '\0');
    }
    kill_group();
    std::error_code ec;
    fs::remove_all(scratch_, ec);
}

fs::path ChromiumBrowser::put_file(const fs::path& name, std::string_view text) const {
    fs::path file = scratch_ / name;
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out.flush()) throw std::runtime_error("cannot write " + file.string());
    }
    if (as_->change && ::chown(file.c_str(), as_->uid, as_->gid) != 0)
        throw std::runtime_error("cannot hand " + file.string() + " to " + as_->name);
    return file;
}

double ChromiumBrowser::since_start() const { return now_s() - started_; }

void ChromiumBrowser::kill_group() {
    for (int* fd : {&to_browser_, &from_browser_})
        if (*fd >= 0) {
            ::close(*fd);
            *fd = -1;
        }
    session_.clear();
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = 0;
}

std::string ChromiumBrowser::log_tail() const { return stderr_tail(read_all(scratch_ / "chromium.log")); }

void ChromiumBrowser::spawn(bool sandbox) {
    sandbox_ = sandbox;
    buffer_.clear();
    const fs::path profile = scratch_ / "profile";
    const std::string err_file = (scratch_ / "chromium.log").string();
    std::vector<std::string> args = chromium_args(chromium_, profile, sandbox);
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_storage = chromium_env(profile);
    std::vector<char*> envp;
    envp.reserve(env_storage.size() + 1);
    for (auto& e : env_storage) envp.push_back(e.data());
    envp.push_back(nullptr);

    // The log is opened by glint's own user, before the switch, so the
    // browser's user never needs a path glint reads back.
    const int in_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const int out_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    const int err_fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    int to[2] = {-1, -1}, from[2] = {-1, -1}, status_pipe[2] = {-1, -1};  // status: the child's errno if exec fails
    if (in_fd < 0 || out_fd < 0 || err_fd < 0 || ::pipe2(to, O_CLOEXEC) != 0 || ::pipe2(from, O_CLOEXEC) != 0 ||
        ::pipe2(status_pipe, O_CLOEXEC) != 0) {
        error_ = fmt::format("cannot open the browser's pipes or {}: {}", err_file, std::strerror(errno));
        for (int fd : {in_fd, out_fd, err_fd, to[0], to[1], from[0], from[1], status_pipe[0], status_pipe[1]})
            if (fd >= 0) ::close(fd);
        return;
    }
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork() failed");
    if (pid == 0) {
        ::setpgid(0, 0);  // its own group: a timeout kills the browser's every process
        // Out of the way of 3 and 4 first, then there: the protocol's fds.
        const int cmd = ::fcntl(to[0], F_DUPFD, 10), reply = ::fcntl(from[1], F_DUPFD, 10);
        ::dup2(in_fd, 0);
        ::dup2(out_fd, 1);
        ::dup2(err_fd, 2);
        int err = cmd < 0 || reply < 0 || ::dup2(cmd, 3) < 0 || ::dup2(reply, 4) < 0 ? errno : 0;
        if (!err && !drop_to(*as_)) err = errno ? errno : EPERM;
        // After the switch of user, which clears it: the browser dies with glint.
        if (!err) ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (!err) ::execve(argv[0], argv.data(), envp.data());
        if (!err) err = errno;
        [[maybe_unused]] const ssize_t n = ::write(status_pipe[1], &err, sizeof err);
        ::_exit(kExecFailed);
    }
    ::setpgid(pid, pid);  // also here, so a kill cannot race the child's own call
    for (int fd : {in_fd, out_fd, err_fd, to[0], from[1], status_pipe[1]}) ::close(fd);
    int exec_errno = 0;
    ssize_t got = 0;
    while ((got = ::read(status_pipe[0], &exec_errno, sizeof exec_errno)) < 0 && errno == EINTR) {
    }
    ::close(status_pipe[0]);
    pid_ = pid;
    to_browser_ = to[1];
    from_browser_ = from[0];
    if (got == ssize_t(sizeof exec_errno)) {
        kill_group();
        error_ = fmt::format("cannot start {} as {}: {}", chromium_.string(), as_->name, std::strerror(exec_errno));
    }
}

DevToolsReply ChromiumBrowser::call(const std::string& method, const nlohmann::json& params, const std::string& session,
                                    double deadline_s) {
    DevToolsReply r;
    if (!alive()) {
        r.error = error_.empty() ? "Chromium is not running" : error_;
        return r;
    }
    const long id = ++next_id_;
    nlohmann::json msg = {{"id", id}, {"method", method}, {"params", params}};
    if (!session.empty()) msg["sessionId"] = session;
    const bool sent = write_all(to_browser_, msg.dump() + '\0');
    for (;;) {
        // Every whole message in the buffer; events and late answers are not waited for.
        for (size_t end; (end = buffer_.find('\0')) != std::string::npos;) {
            nlohmann::json m = nlohmann::json::parse(buffer_.begin(), buffer_.begin() + long(end), nullptr, false);
            buffer_.erase(0, end + 1);
            if (!m.is_object() || !m.contains("id") || m["id"] != id) continue;
            if (m.contains("error")) {
                r.error = m["error"].value("message", std::string("an error without a message"));
                return r;
            }
            r.ok = true;
            r.result = m.value("result", nlohmann::json::object());
            return r;
        }
        const double left = deadline_s - since_start();
        if (left <= 0) {
            r.timed_out = true;
            kill_group();
            r.error = fmt::format("no answer to {}", method);
            return r;
        }
        pollfd p{from_browser_, POLLIN, 0};
        const int n = ::poll(&p, 1, int(std::min(left, 1.0) * 1000.0) + 1);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) continue;
        char chunk[1 << 16];
        const ssize_t got = ::read(from_browser_, chunk, sizeof chunk);
        if (got < 0 && errno == EINTR) continue;
        if (got > 0) {
            buffer_.append(chunk, size_t(got));
            continue;
        }
        // The browser closed its end: it ended (or is ending) without answering.
        int status = 0;
        pid_t w = 0;
        for (int tries = 0; tries < kExitPolls && (w = ::waitpid(pid_, &status, WNOHANG)) == 0; ++tries)
            std::this_thread::sleep_for(kExitPoll);
        const std::string how = w == pid_
                                    ? (WIFEXITED(status) ? fmt::format("exited with status {}", WEXITSTATUS(status))
                                                         : fmt::format("was killed by signal {}", WTERMSIG(status)))
                                    : "closed its DevTools pipe";
        if (w == pid_) {  // reaped: what is left of its group goes, nobody to wait for
            ::kill(-pid_, SIGKILL);
            pid_ = 0;
        }
        kill_group();
        r.error = fmt::format("Chromium {} before answering {}{}{}", how, method, sent ? "" : " (it took no command)",
                              log_tail());
        return r;
    }
}

bool ChromiumBrowser::connect(double launch_s) {
    if (connected()) return true;
    for (;;) {
        if (!alive()) return false;
        DevToolsReply targets = call("Target.getTargets", nlohmann::json::object(), "", launch_s);
        if (!targets.ok && !targets.timed_out && sandbox_ && no_sandbox_.empty()) {
            // The probe passed but Chromium's sandbox still did not start (a
            // seccomp policy, a missing helper): once more without, and the report says so.
            const std::string log = read_all(scratch_ / "chromium.log");
            std::istringstream lines(log);
            for (std::string line; std::getline(lines, line);)
                if (line.find("andbox") != std::string::npos) {
                    no_sandbox_ = "Chromium's sandbox did not start: " + line.substr(0, kQuotedLogLine);
                    break;
                }
            if (!no_sandbox_.empty()) {
                spawn(false);
                continue;
            }
        }
        if (!targets.ok) {
            error_ = targets.timed_out ? fmt::format("Chromium did not start within {:g} s{}", launch_s, log_tail())
                                       : targets.error;
            return false;
        }
        std::string page;
        for (const auto& t : targets.result.value("targetInfos", nlohmann::json::array()))
            if (t.value("type", "") == "page") page = t.value("targetId", "");
        if (page.empty()) {
            const DevToolsReply made = call("Target.createTarget", {{"url", "about:blank"}}, "", launch_s);
            if (made.ok) page = made.result.value("targetId", "");
        }
        const DevToolsReply attached =
            page.empty() ? DevToolsReply{}
                         : call("Target.attachToTarget", {{"targetId", page}, {"flatten", true}}, "", launch_s);
        if (!attached.ok) {
            error_ = attached.error.empty() ? "Chromium has no page to attach to" : attached.error;
            kill_group();
            return false;
        }
        session_ = attached.result.value("sessionId", "");
        launch_s_ = since_start();
        return connected();
    }
}

DevToolsReply ChromiumBrowser::page_call(const std::string& method, const nlohmann::json& params, double timeout_s) {
    if (!connected()) {
        DevToolsReply r;
        r.error = error_.empty() ? "Chromium is not connected" : error_;
        return r;
    }
    return call(method, params, session_, since_start() + timeout_s);
}

}  // namespace glint
