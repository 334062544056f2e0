#pragma once
// Debian's headless Chromium as a second WebGL 2 implementation: ANGLE on
// SwiftShader (a CPU Vulkan), independent of Mesa. One browser is started and
// driven over the DevTools protocol on --remote-debugging-pipe (fds 3 and 4,
// NUL-terminated JSON): glint navigates its page to the prepared cross-check
// page and asks for each case's pixels with Runtime.evaluate, so the launch
// and the shader's compile are paid once, not once per page.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <sys/types.h>

namespace glint {

// $GLINT_CHROMIUM, else chromium or chromium-browser on PATH.
std::optional<std::filesystem::path> find_chromium();

// One answer. (The NOLINT: json's implicit members throw only when memory runs out.)
struct DevToolsReply {  // NOLINT(bugprone-exception-escape)
    bool ok = false;
    bool timed_out = false;  // no answer in time: the browser was killed
    nlohmann::json result;   // the command's "result"
    std::string error;       // why not ok: the protocol's error, or the browser's end with its stderr's tail
};

// One headless Chromium and its first page, attached. The student's shader is
// compiled in Chromium's GPU process, so Chromium never runs as root: as root
// glint drops it to `nobody` (its profile directory is handed to that user).
// Its sandbox runs where the kernel lets that user create the namespaces it
// needs (probed first; a browser that still ends for want of a sandbox is
// started once more without); otherwise --no-sandbox, and no_sandbox() says
// why. It runs in its own process group, which a timeout and the destructor
// kill whole.
class ChromiumBrowser {
public:
    // Starts the browser and returns at once (its first page already creates a
    // WebGL 2 context, so the GPU process starts while glint does other work);
    // connect() waits for it.
    explicit ChromiumBrowser(const std::filesystem::path& chromium);
    ~ChromiumBrowser();
    ChromiumBrowser(const ChromiumBrowser&) = delete;
    ChromiumBrowser& operator=(const ChromiumBrowser&) = delete;

    // Waits at most `launch_s` (from the start) for the browser to answer and
    // attaches to its page; false with error() when it cannot.
    bool connect(double launch_s);
    // A command to the attached page; the browser is killed when no answer
    // comes within `timeout_s` (wall time).
    DevToolsReply page_call(const std::string& method, const nlohmann::json& params, double timeout_s);

    // Writes `text` into the browser's own directory, readable by its user; its path.
    std::filesystem::path put_file(const std::filesystem::path& name, std::string_view text) const;

    bool alive() const { return pid_ > 0; }
    bool connected() const { return !session_.empty() && alive(); }
    const std::string& error() const { return error_; }
    const std::string& user() const { return user_; }              // "nobody (uid 65534)", or glint's own user
    const std::string& no_sandbox() const { return no_sandbox_; }  // "" when its sandbox runs
    double launch_s() const { return launch_s_; }                  // start to connected

private:
    void spawn(bool sandbox);
    void kill_group();
    DevToolsReply call(const std::string& method, const nlohmann::json& params, const std::string& session,
                       double deadline_s);
    std::string log_tail() const;
    double since_start() const;

    std::filesystem::path chromium_, scratch_;
    pid_t owner_ = 0;  // glint's process that started it: a forked child never closes it
    pid_t pid_ = 0;
    int to_browser_ = -1, from_browser_ = -1;
    std::string buffer_;
    long next_id_ = 0;
    std::string session_;
    std::string error_, user_, no_sandbox_;
    bool sandbox_ = true;
    double started_ = 0.0, launch_s_ = 0.0;
    struct RunAs;
    std::unique_ptr<RunAs> as_;
};

}  // namespace glint
