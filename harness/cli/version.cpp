#include "cli/version.hpp"

#include <glslang/build_info.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "check/data_paths.hpp"
#include "gl/egl_context.hpp"
#include "isolate/supervisor.hpp"

#ifndef GLINT_VERSION
#define GLINT_VERSION "unknown"
#endif
#ifndef GLINT_BUILD_EGL_VERSION
#define GLINT_BUILD_EGL_VERSION ""
#endif
#ifndef GLINT_BUILD_MESA_VERSION
#define GLINT_BUILD_MESA_VERSION ""
#endif

namespace glint {

namespace {

// The driver's own words, asked in a child process: a driver that crashes or
// hangs makes --version say so instead of taking glint down.
std::string driver_line() {
    const ChildOutcome child = run_isolated(
        [](int fd) {
            try {
                const GlInfo& i = GlContext::acquire(GlApi::gles3).info();
                send_progress(fd, nlohmann::json{{"vendor", i.vendor}, {"renderer", i.renderer}, {"version", i.version},
                                                 {"platform", i.platform}}
                                      .dump());
            } catch (const std::exception& e) {
                send_progress(fd, nlohmann::json{{"error", e.what()}}.dump());
            }
            return 0;
        },
        {10.0, 0});
    for (const auto& line : child.lines) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded()) continue;
        if (j.contains("error")) return "no EGL context: " + j.value("error", "");
        return fmt::format("{} | {} | {} (EGL {})", j.value("version", ""), j.value("renderer", ""),
                           j.value("vendor", ""), j.value("platform", ""));
    }
    return "no EGL context: the probe " + child.describe();
}

}  // namespace

std::string version_text() {
    std::string s = fmt::format("glint {}\n", GLINT_VERSION);
    s += fmt::format("glslang {}.{}.{}{} (built with its headers)\n", GLSLANG_VERSION_MAJOR, GLSLANG_VERSION_MINOR,
                     GLSLANG_VERSION_PATCH, GLSLANG_VERSION_FLAVOR);
    std::string built;
    if (*GLINT_BUILD_EGL_VERSION) built += fmt::format("libegl {} (pkg-config egl)", GLINT_BUILD_EGL_VERSION);
    if (*GLINT_BUILD_MESA_VERSION)
        built += fmt::format("{}Mesa {} (libegl-mesa0 package)", built.empty() ? "" : ", ", GLINT_BUILD_MESA_VERSION);
    if (!built.empty()) s += "built against " + built + "\n";
    s += "driver: " + driver_line() + "\n";
    s += "data: " + default_data_root().string();
    return s;
}

}  // namespace glint
