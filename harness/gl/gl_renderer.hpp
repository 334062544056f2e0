#pragma once
// Draws one mesh with one program twice, reading both back:
//  * into RGBA8 + depth24 under ShaderLabWeb's exact render state (its Model
//    pass): what the student sees, NaN stored as 0 and blended like the canvas;
//  * into RGBA32F + depth24 with blending off, so the raw fragColor of the
//    visible surface (below 0, above 1, NaN, Inf) stays observable. Blending a
//    float target would let a hidden fragment's NaN leak through (NaN * 0 is
//    NaN), which ShaderLabWeb's UNORM target never shows.
#include <map>
#include <memory>
#include <vector>

#include "gl/gl_program.hpp"
#include "mesh/mesh.hpp"
#include "scene/binding.hpp"
#include "util/image.hpp"

namespace glint {

class GlRenderer {
public:
    GlRenderer() = default;
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    struct Output {
        FloatImage raw;         // visible surface's fragColor, unclamped (background (0,0,0,1))
        // ShaderLabWeb's Model pass target (alpha-blended RGBA8); empty when every
        // fragment's alpha is exactly 1, where blending is the identity and the
        // target holds the float render quantised: that second draw (and
        // llvmpipe's compile of its blend variant) is skipped.
        Rgba8Image model_pass;
        Image<uint8_t> drawn;   // 1 where a fragment was written: a black object on black is still drawn
    };
    // Throws std::runtime_error on a GL failure (incomplete framebuffer, GL error).
    Output render(const GlProgram& program, const Binding& binding, const std::vector<UniformValue>& uniforms,
                  const std::shared_ptr<const Mesh>& mesh, int width, int height);

    // The sanitizer's render (shader/sanitizer.hpp): a program instrumented with
    // `layout(location = 1) out uvec4 glint_sanitizer` drawn into RGBA32F +
    // RGBA32UI + depth24 with blending off; per pixel of the visible surface,
    // the fragment's flag word (x) and the vertex sites its triangle met (y),
    // 0 where nothing was drawn.
    struct SanitizerFlags {
        Image<uint32_t> fragment, vertex;
    };
    SanitizerFlags render_sanitizer(const GlProgram& program, const Binding& binding,
                                    const std::vector<UniformValue>& uniforms, const std::shared_ptr<const Mesh>& mesh,
                                    int width, int height);

private:
    struct GpuMesh {
        std::shared_ptr<const Mesh> mesh;  // keeps the key alive
        unsigned vao = 0, position = 0, normal = 0, uv = 0, index = 0;
    };
    GpuMesh& upload(const std::shared_ptr<const Mesh>& mesh);
    void ensure_targets(int width, int height);
    void draw(const GlProgram& program, const Binding& binding, const std::vector<UniformValue>& uniforms,
              const GpuMesh& g, size_t index_count, bool blend, const std::vector<unsigned>& textures,
              bool sanitizer = false);

    std::map<const Mesh*, GpuMesh> meshes_;
    unsigned float_fbo_ = 0, unorm_fbo_ = 0, float_colour_ = 0, unorm_colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
    // The sanitizer's target: its own colour and flag buffers, the depth buffer shared; made on first use.
    unsigned flags_fbo_ = 0, flags_colour_ = 0, flags_ = 0;
    int flags_width_ = 0, flags_height_ = 0;
};

}  // namespace glint
