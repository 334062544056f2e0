#pragma once
// Debian's headless Chromium as a second WebGL 2 implementation: ANGLE on
// SwiftShader (a CPU Vulkan), independent of Mesa. One launch renders a whole
// page; --dump-dom returns the DOM after the page's script has run.
#include <filesystem>
#include <optional>
#include <string>

namespace glint {

// $GLINT_CHROMIUM, else chromium or chromium-browser on PATH.
std::optional<std::filesystem::path> find_chromium();

struct ChromiumRun {
    bool ok = false;
    std::string dom;     // stdout: the serialised DOM
    std::string error;   // why not ok: did not start, timed out, exit status, with the tail of its stderr
    double wall_s = 0.0;
    bool timed_out = false;
    std::string user;        // whom it ran as: "nobody (uid 65534)", or glint's own user when not root
    std::string no_sandbox;  // "" when Chromium's own sandbox ran; else why it could not
};

// Loads file://`page` in a fresh profile under `scratch` and dumps its DOM;
// killed (with its whole process group) after `timeout_s` of wall time.
// The student's shader is compiled in Chromium's GPU process, so Chromium never
// runs as root: as root glint drops it to `nobody` (and `scratch` is handed to
// that user). Its sandbox runs where the kernel lets that user create the
// namespaces it needs (probed first; a launch that still fails for want of a
// sandbox is tried once more without); otherwise --no-sandbox, and `no_sandbox`
// says why.
ChromiumRun dump_dom(const std::filesystem::path& chromium, const std::filesystem::path& page,
                     const std::filesystem::path& scratch, double timeout_s);

}  // namespace glint
