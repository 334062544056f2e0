#pragma once
// Draws one mesh with one program into an offscreen RGBA32F + depth24 target
// under ShaderLabWeb's render state, and reads the raw floats back, so values
// below 0, above 1, NaN and Inf in fragColor stay observable.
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

    // Throws std::runtime_error on a GL failure (incomplete framebuffer, GL error).
    FloatImage render(const GlProgram& program, const Binding& binding, const std::vector<UniformValue>& uniforms,
                      const std::shared_ptr<const Mesh>& mesh, int width, int height);

private:
    struct GpuMesh {
        std::shared_ptr<const Mesh> mesh;  // keeps the key alive
        unsigned vao = 0, position = 0, normal = 0, uv = 0, index = 0;
    };
    GpuMesh& upload(const std::shared_ptr<const Mesh>& mesh);
    void ensure_target(int width, int height);

    std::map<const Mesh*, GpuMesh> meshes_;
    unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace glint
