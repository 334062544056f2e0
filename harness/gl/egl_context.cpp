#include "gl/egl_context.hpp"

#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>

namespace glint {
namespace {

struct Display {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string platform;
};

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

Display& display() {
    static Display d = [] {
        if (llvmpipe_forced()) {
            // Must be set before the first EGL call loads Mesa's driver.
            setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
            setenv("GALLIUM_DRIVER", "llvmpipe", 1);
        }
        Display out;
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
            out.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            out.platform = "surfaceless";
        }
        if (out.display == EGL_NO_DISPLAY && has_extension(client, "EGL_EXT_platform_device")) {
            // Vendor drivers (NVIDIA) offer devices rather than Mesa's surfaceless platform.
            EGLDeviceEXT devices[8];
            EGLint count = 0;
            if (eglQueryDevicesEXT(8, devices, &count) && count > 0) {
                out.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
                out.platform = "device";
            }
        }
        if (out.display == EGL_NO_DISPLAY)
            throw std::runtime_error("EGL offers neither EGL_MESA_platform_surfaceless nor EGL_EXT_platform_device");
        EGLint major = 0, minor = 0;
        if (!eglInitialize(out.display, &major, &minor))
            throw std::runtime_error(fmt::format("eglInitialize failed (0x{:x})", eglGetError()));
        return out;
    }();
    return d;
}

}  // namespace

bool llvmpipe_forced() {
    const char* v = std::getenv("GLINT_GL_DRIVER");
    return !(v && std::string(v) == "native");
}

GlContext& GlContext::acquire(GlApi api) {
    static std::map<GlApi, std::unique_ptr<GlContext>> contexts;
    auto& slot = contexts[api];
    if (!slot) slot.reset(new GlContext(api));
    slot->make_current();
    return *slot;
}

GlContext::GlContext(GlApi api) : api_(api) {
    Display& d = display();
    const bool es = api == GlApi::gles3;
    if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API))
        throw std::runtime_error(fmt::format("eglBindAPI({}) failed", es ? "OpenGL ES" : "OpenGL"));

    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(eglQueryString(d.display, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                               es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(d.display, want, &config, 1, &n) || n == 0)
            throw std::runtime_error("no EGL config for an offscreen context");
    }
    const EGLint es_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    const EGLint gl_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(d.display, config, EGL_NO_CONTEXT, es ? es_attribs : gl_attribs);
    if (context_ == EGL_NO_CONTEXT)
        throw std::runtime_error(fmt::format("eglCreateContext({}) failed (0x{:x})", es ? "GLES 3.0" : "GL 4.5 core",
                                             eglGetError()));
    make_current();
    info_.vendor = reinterpret_cast<const char*>(glGetString(GL_VENDOR));
    info_.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    info_.platform = d.platform;
    if (llvmpipe_forced() && info_.renderer.find("llvmpipe") == std::string::npos)
        throw std::runtime_error(fmt::format("llvmpipe was forced but EGL gave renderer \"{}\"", info_.renderer));
}

void GlContext::make_current() {
    Display& d = display();
    eglBindAPI(api_ == GlApi::gles3 ? EGL_OPENGL_ES_API : EGL_OPENGL_API);
    if (!eglMakeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_)))
        throw std::runtime_error(fmt::format("eglMakeCurrent failed (0x{:x})", eglGetError()));
}

}  // namespace glint
