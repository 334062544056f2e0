#pragma once
// One headless EGL context per API per process, created on first use and reused
// by every case. Mesa's surfaceless platform with llvmpipe forced is the
// default; GLINT_GL_DRIVER=native keeps whatever driver EGL finds (a vendor GPU).
#include <string>

namespace glint {

enum class GlApi { gles3, desktop45 };

struct GlInfo {
    std::string vendor;
    std::string renderer;
    std::string version;
    std::string platform;  // "surfaceless" or "device"
};

class GlContext {
public:
    // Makes the context for `api` current, creating it on first use. Throws
    // std::runtime_error when EGL or the driver cannot provide it.
    static GlContext& acquire(GlApi api);
    const GlInfo& info() const { return info_; }
    GlApi api() const { return api_; }

    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

private:
    explicit GlContext(GlApi api);
    void make_current();
    GlApi api_;
    void* context_ = nullptr;
    GlInfo info_;
};

// True unless GLINT_GL_DRIVER=native: glint then insists on llvmpipe.
bool llvmpipe_forced();

}  // namespace glint
