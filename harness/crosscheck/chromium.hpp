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
};

// Loads file://`page` in a fresh profile under `scratch` and dumps its DOM;
// killed (with its whole process group) after `timeout_s`.
ChromiumRun dump_dom(const std::filesystem::path& chromium, const std::filesystem::path& page,
                     const std::filesystem::path& scratch, double timeout_s);

}  // namespace glint
