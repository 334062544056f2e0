#include "crosscheck/chromium.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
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

ChromiumRun dump_dom(const fs::path& chromium, const fs::path& page, const fs::path& scratch, double timeout_s) {
    ChromiumRun run;
    const fs::path profile = scratch / "chromium-profile";
    fs::create_directories(profile);
    const std::string out_file = (scratch / "dom.html").string(), err_file = (scratch / "chromium.log").string();
    // The flags that give real WebGL 2 headless without a GPU, without
    // touching the network or the user's profile.
    std::vector<std::string> args{chromium.string(),
                                  "--headless=new",
                                  "--no-sandbox",
                                  "--use-gl=angle",
                                  "--use-angle=swiftshader",
                                  "--enable-unsafe-swiftshader",
                                  "--ignore-gpu-blocklist",
                                  "--force-device-scale-factor=1",
                                  "--no-first-run",
                                  "--disable-background-networking",
                                  "--disable-component-update",
                                  "--disable-sync",
                                  "--disable-extensions",
                                  "--disable-dev-shm-usage",
                                  "--mute-audio",
                                  "--user-data-dir=" + profile.string(),
                                  "--dump-dom",
                                  "file://" + fs::absolute(page).string()};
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

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setpgroup(&attr, 0);  // its own group: a timeout kills the browser's every process
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    pid_t pid = 0;
    const auto start = std::chrono::steady_clock::now();
    const int rc = posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) {
        run.error = fmt::format("cannot start {}: {}", chromium.string(), std::strerror(rc));
        return run;
    }
    int status = 0;
    bool timed_out = false;
    for (;;) {
        const pid_t w = ::waitpid(pid, &status, WNOHANG);
        if (w == pid || (w < 0 && errno != EINTR)) break;
        run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (run.wall_s > timeout_s) {
            timed_out = true;
            ::kill(-pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(-pid, SIGKILL);  // helpers (GPU, renderer processes) that outlived the browser
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string err = read_all(err_file);
    if (timed_out) {
        run.error = fmt::format("Chromium did not finish within {:g} s{}", timeout_s, stderr_tail(err));
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        run.error = WIFEXITED(status) ? fmt::format("Chromium exited with status {}{}", WEXITSTATUS(status), stderr_tail(err))
                                      : fmt::format("Chromium was killed by signal {}{}", WTERMSIG(status), stderr_tail(err));
    } else {
        run.dom = read_all(out_file);
        run.ok = true;
    }
    return run;
}

}  // namespace glint
