#include "gl/gl_renderer.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <epoxy/gl.h>
#include <fmt/format.h>

namespace glint {
namespace {

// The raw pass's clear value (see draw()); exact equality marks a pixel no fragment reached.
constexpr GLfloat kUndrawn[4] = {-65504.0f, 12345.0f, -0.0078125f, -3.0f};

void check_gl(const char* what) {
    if (GLenum e = glGetError(); e != GL_NO_ERROR) throw std::runtime_error(fmt::format("GL error 0x{:x} in {}", e, what));
}

template <typename Vec, int N>
GLuint make_buffer(const std::vector<Vec>& data) {
    std::vector<float> floats;
    floats.reserve(data.size() * N);
    for (const auto& v : data)
        for (int i = 0; i < N; ++i) floats.push_back(static_cast<float>(v[i]));
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(floats.size() * sizeof(float)), floats.data(), GL_STATIC_DRAW);
    return buffer;
}

void upload_uniform(GLint location, const Value& v) {
    std::vector<float> f(v.data.begin(), v.data.end());
    std::vector<GLint> i(v.data.begin(), v.data.end());
    switch (v.type) {
        case GlslType::float_: glUniform1fv(location, 1, f.data()); break;
        case GlslType::vec2: glUniform2fv(location, 1, f.data()); break;
        case GlslType::vec3: glUniform3fv(location, 1, f.data()); break;
        case GlslType::vec4: glUniform4fv(location, 1, f.data()); break;
        case GlslType::int_: case GlslType::bool_: glUniform1iv(location, 1, i.data()); break;
        case GlslType::ivec2: case GlslType::bvec2: glUniform2iv(location, 1, i.data()); break;
        case GlslType::ivec3: case GlslType::bvec3: glUniform3iv(location, 1, i.data()); break;
        case GlslType::ivec4: case GlslType::bvec4: glUniform4iv(location, 1, i.data()); break;
        case GlslType::uint_: { GLuint u = GLuint(v.data[0]); glUniform1uiv(location, 1, &u); break; }
        case GlslType::mat2: glUniformMatrix2fv(location, 1, GL_FALSE, f.data()); break;
        case GlslType::mat3: glUniformMatrix3fv(location, 1, GL_FALSE, f.data()); break;
        case GlslType::mat4: glUniformMatrix4fv(location, 1, GL_FALSE, f.data()); break;
        default: break;
    }
}

// --bind SAMPLER=R,G,B[,A]: a 1x1 texture of that colour (a cube map: each
// face), sampled the same everywhere, as a constant image a browser loads.
// Stored as RGBA32F so that the shader reads the colour exactly: in RGBA8,
// 0.5 would be 128/255 and a flat normal map (0.5, 0.5, 1) would tilt every
// normal by 0.32 degrees. GL ES 3.0 samples a float texture with NEAREST
// filtering and no mipmaps without any extension; a 1x1 texture filters to
// the same texel either way.
GLuint make_constant_texture(GlslType type, const std::array<double, 4>& rgba) {
    GLfloat texel[4];
    for (size_t i = 0; i < 4; ++i) texel[i] = GLfloat(rgba[i]);
    const GLenum target = type == GlslType::sampler_cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(target, texture);
    if (target == GL_TEXTURE_2D) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, texel);
    } else {
        for (GLenum face = 0; face < 6; ++face)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, texel);
    }
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    check_gl("constant texture upload");
    return texture;
}

// A texture bound to a semantic colour takes this case's value, which
// evaluate_uniforms hands over as a texel (never uploaded as a uniform).
std::array<double, 4> texture_colour(const TextureBinding& t, const std::vector<UniformValue>& uniforms) {
    if (!t.semantic) return t.rgba;
    for (const auto& u : uniforms)
        if (u.texel && u.name == t.name && u.value.data.size() == 4)
            return {u.value.data[0], u.value.data[1], u.value.data[2], u.value.data[3]};
    return t.rgba;
}

// One constant texture per bound sampler, in the binding's order: what both
// the plain render and the sanitizer's render draw with.
std::vector<unsigned> constant_textures(const Binding& binding, const std::vector<UniformValue>& uniforms) {
    std::vector<unsigned> textures;
    for (const auto& t : binding.textures) textures.push_back(make_constant_texture(t.type, texture_colour(t, uniforms)));
    return textures;
}

}  // namespace

GlRenderer::~GlRenderer() {
    for (auto& [key, m] : meshes_) {
        GLuint buffers[] = {m.position, m.normal, m.uv, m.index};
        glDeleteBuffers(GLsizei(std::size(buffers)), buffers);
        glDeleteVertexArrays(1, &m.vao);
    }
    const GLuint fbos[] = {float_fbo_, unorm_fbo_, flags_fbo_};
    const GLuint rbs[] = {float_colour_, unorm_colour_, depth_, flags_colour_, flags_};
    glDeleteFramebuffers(GLsizei(std::size(fbos)), fbos);
    glDeleteRenderbuffers(GLsizei(std::size(rbs)), rbs);
}

GlRenderer::GpuMesh& GlRenderer::upload(const std::shared_ptr<const Mesh>& mesh) {
    auto it = meshes_.find(mesh.get());
    if (it != meshes_.end()) return it->second;
    GpuMesh g;
    g.mesh = mesh;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    g.position = make_buffer<glm::dvec3, 3>(mesh->positions);
    if (mesh->has_normals()) g.normal = make_buffer<glm::dvec3, 3>(mesh->normals);
    if (mesh->has_uvs()) g.uv = make_buffer<glm::dvec2, 2>(mesh->uvs);
    glGenBuffers(1, &g.index);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.index);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh->indices.size() * sizeof(uint32_t)), mesh->indices.data(),
                 GL_STATIC_DRAW);
    check_gl("mesh upload");
    return meshes_.emplace(mesh.get(), g).first->second;
}

void GlRenderer::ensure_targets(int width, int height) {
    if (float_fbo_ && width == width_ && height == height_) return;
    if (!float_fbo_) {
        glGenFramebuffers(1, &float_fbo_);
        glGenFramebuffers(1, &unorm_fbo_);
        glGenRenderbuffers(1, &float_colour_);
        glGenRenderbuffers(1, &unorm_colour_);
        glGenRenderbuffers(1, &depth_);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, float_colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, unorm_colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    for (auto [fbo, colour, what] : {std::tuple{float_fbo_, float_colour_, "RGBA32F"}, std::tuple{unorm_fbo_, unorm_colour_, "RGBA8"}}) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        if (GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER); s != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error(fmt::format("{} + depth24 framebuffer incomplete (0x{:x})", what, s));
    }
    width_ = width;
    height_ = height;
}

void GlRenderer::draw(const GlProgram& program, const Binding& binding, const std::vector<UniformValue>& uniforms,
                      const GpuMesh& g, size_t index_count, bool blend, const std::vector<unsigned>& textures,
                      bool sanitizer) {
    glViewport(0, 0, width_, height_);
    // ShaderLabWeb's Model pass state (shaderlabweb.md section 6).
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    if (blend) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // The raw pass starts from a value no lighting shader writes, so that
    // render() can tell "drawn black" from "not drawn" (discard, w = 0).
    // glClearBufferfv: glClearColor clamps to [0, 1] on GL ES 3.0.
    if (!blend) glClearBufferfv(GL_COLOR, 0, kUndrawn);
    if (sanitizer) {
        // An integer buffer is cleared only by glClearBuffer*; 0 is "no flag".
        const GLuint zero[4] = {0, 0, 0, 0};
        glClearBufferuiv(GL_COLOR, 1, zero);
    }

    glUseProgram(program.id());
    for (const auto& u : uniforms) {
        if (u.texel || u.attribute) continue;  // a sampler's colour is in the texture; an attribute's is below
        const GLint location = glGetUniformLocation(program.id(), u.name.c_str());
        if (location >= 0) upload_uniform(location, u.value);  // the driver may drop what glslang kept
    }
    for (size_t i = 0; i < binding.textures.size(); ++i) {
        const TextureBinding& t = binding.textures[i];
        glActiveTexture(GLenum(GL_TEXTURE0 + i));
        glBindTexture(t.type == GlslType::sampler_cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, textures[i]);
        const GLint location = glGetUniformLocation(program.id(), t.name.c_str());
        if (location >= 0) glUniform1i(location, GLint(i));
    }
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(g.vao);
    GLint max_attribs = 0;
    glGetIntegerv(GL_MAX_VERTEX_ATTRIBS, &max_attribs);
    for (GLint i = 0; i < max_attribs; ++i) glDisableVertexAttribArray(GLuint(i));
    for (const auto& a : binding.attributes) {
        const GLint location = glGetAttribLocation(program.id(), a.name.c_str());
        if (location < 0) continue;
        if (a.semantic == AttributeSemantic::constant) {
            // Bound to a constant or a semantic: the generic value, array disabled.
            const std::array<double, 4> v = attribute_value(a, uniforms);
            glDisableVertexAttribArray(GLuint(location));
            glVertexAttrib4f(GLuint(location), GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]), GLfloat(v[3]));
            continue;
        }
        GLuint buffer = a.semantic == AttributeSemantic::position ? g.position
                        : a.semantic == AttributeSemantic::normal ? g.normal
                                                                  : g.uv;
        if (!buffer) {
            // The mesh lacks it: ShaderLabWeb leaves the array disabled, so the generic value (0,0,0,1) is read.
            glVertexAttrib4f(GLuint(location), 0.0f, 0.0f, 0.0f, 1.0f);
            continue;
        }
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glEnableVertexAttribArray(GLuint(location));
        glVertexAttribPointer(GLuint(location), a.semantic == AttributeSemantic::texture_coordinates ? 2 : 3, GL_FLOAT,
                              GL_FALSE, 0, nullptr);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.index);
    glDrawElements(GL_TRIANGLES, GLsizei(index_count), GL_UNSIGNED_INT, nullptr);
}

GlRenderer::Output GlRenderer::render(const GlProgram& program, const Binding& binding,
                                      const std::vector<UniformValue>& uniforms,
                                      const std::shared_ptr<const Mesh>& mesh, int width, int height) {
    ensure_targets(width, height);
    const GpuMesh& g = upload(mesh);
    Output out{FloatImage(width, height), Rgba8Image(), Image<uint8_t>(width, height)};
    glPixelStorei(GL_PACK_ALIGNMENT, 4);

    const std::vector<unsigned> textures = constant_textures(binding, uniforms);

    glBindFramebuffer(GL_FRAMEBUFFER, float_fbo_);
    draw(program, binding, uniforms, g, mesh->indices.size(), false, textures);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, out.raw.pixels.data());
    check_gl("draw and readback");
    out.drawn = Image<uint8_t>(width, height, 1);
    const glm::vec4 undrawn(kUndrawn[0], kUndrawn[1], kUndrawn[2], kUndrawn[3]);
    for (size_t i = 0; i < out.raw.size(); ++i)
        if (out.raw.pixels[i] == undrawn) {
            out.drawn.pixels[i] = 0;
            out.raw.pixels[i] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // what the Model pass clears to
        }
    const bool opaque = std::all_of(out.raw.pixels.begin(), out.raw.pixels.end(), [](const auto& p) { return p.a == 1.0f; });
    if (!opaque) {
        out.model_pass = Rgba8Image(width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, unorm_fbo_);
        draw(program, binding, uniforms, g, mesh->indices.size(), true, textures);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.model_pass.pixels.data());
        check_gl("draw and readback");
    }
    if (!textures.empty()) glDeleteTextures(GLsizei(textures.size()), textures.data());
    return out;
}

GlRenderer::SanitizerFlags GlRenderer::render_sanitizer(const GlProgram& program, const Binding& binding,
                                                        const std::vector<UniformValue>& uniforms,
                                                        const std::shared_ptr<const Mesh>& mesh, int width,
                                                        int height) {
    ensure_targets(width, height);
    if (!flags_fbo_ || flags_width_ != width || flags_height_ != height) {
        if (!flags_fbo_) {
            glGenFramebuffers(1, &flags_fbo_);
            glGenRenderbuffers(1, &flags_colour_);
            glGenRenderbuffers(1, &flags_);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, flags_colour_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, flags_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32UI, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, flags_fbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, flags_colour_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, flags_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glDrawBuffers(2, buffers);
        if (GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER); s != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error(fmt::format("RGBA32F + RGBA32UI + depth24 framebuffer incomplete (0x{:x})", s));
        flags_width_ = width;
        flags_height_ = height;
    }
    const GpuMesh& g = upload(mesh);
    const std::vector<unsigned> textures = constant_textures(binding, uniforms);
    glBindFramebuffer(GL_FRAMEBUFFER, flags_fbo_);
    draw(program, binding, uniforms, g, mesh->indices.size(), false, textures, true);
    std::vector<GLuint> words(size_t(width) * size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, width, height, GL_RGBA_INTEGER, GL_UNSIGNED_INT, words.data());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    check_gl("sanitizer draw and readback");
    if (!textures.empty()) glDeleteTextures(GLsizei(textures.size()), textures.data());
    SanitizerFlags out{Image<uint32_t>(width, height), Image<uint32_t>(width, height)};
    for (size_t i = 0; i < out.fragment.size(); ++i) {
        out.fragment.pixels[i] = words[i * 4];
        out.vertex.pixels[i] = words[i * 4 + 1];
    }
    return out;
}

}  // namespace glint
