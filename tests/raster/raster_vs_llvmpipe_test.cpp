// glint::exact_coverage against llvmpipe, pixel by pixel. Each case is a set of
// triangles given as float clip-space positions; GL draws them (one id per
// triangle, written to an R32I target, depth LESS into a 24-bit buffer) and the
// CPU rasterises the very same float values, widened to double.
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/vec4.hpp>

#include "gl/egl_context.hpp"
#include "reference/rasteriser.hpp"
#include "util/image.hpp"

namespace glint {
namespace {

using Tri = std::array<glm::vec4, 3>;

struct Case {
    int width = 32;
    int height = 32;
    std::vector<Tri> tris;
};

// ---- GL side ----------------------------------------------------------------

const char* kVertex = R"(#version 300 es
layout(location = 0) in vec4 a_position;
layout(location = 1) in int a_id;
flat out int v_id;
void main() {
    v_id = a_id;
    gl_Position = a_position;
}
)";

const char* kFragment = R"(#version 300 es
precision highp float;
precision highp int;
flat in int v_id;
layout(location = 0) out ivec4 o_id;
void main() { o_id = ivec4(v_id, 0, 0, 1); }
)";

GLuint compile(GLenum type, const char* text) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = GL_FALSE;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("shader compile failed: ") + log);
    }
    return s;
}

// Draws every triangle of a case in order into an R32I + DEPTH24 target and reads
// back the id per pixel (-1 where nothing was drawn). Rows bottom-up, as glint's Image.
class GlCoverage {
public:
    GlCoverage() {
        GlContext::acquire(GlApi::gles3);
        program_ = glCreateProgram();
        GLuint vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
        glAttachShader(program_, vs);
        glAttachShader(program_, fs);
        glLinkProgram(program_);
        glDeleteShader(vs);
        glDeleteShader(fs);
        GLint ok = GL_FALSE;
        glGetProgramiv(program_, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE) throw std::runtime_error("program link failed");
        glGenVertexArrays(1, &vao_);
        glGenBuffers(2, buffers_);
        glGenFramebuffers(1, &fbo_);
        glGenRenderbuffers(2, rbs_);
    }

    Image<int32_t> draw(const Case& c) {
        GlContext::acquire(GlApi::gles3);
        if (c.width != width_ || c.height != height_) {
            glBindRenderbuffer(GL_RENDERBUFFER, rbs_[0]);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_R32I, c.width, c.height);
            glBindRenderbuffer(GL_RENDERBUFFER, rbs_[1]);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, c.width, c.height);
            glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbs_[0]);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbs_[1]);
            if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
                throw std::runtime_error("R32I + DEPTH24 framebuffer incomplete");
            width_ = c.width;
            height_ = c.height;
        }
        std::vector<float> pos;
        std::vector<int32_t> ids;
        for (size_t t = 0; t < c.tris.size(); ++t)
            for (const glm::vec4& v : c.tris[t]) {
                pos.insert(pos.end(), {v.x, v.y, v.z, v.w});
                ids.push_back(int32_t(t));
            }
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glViewport(0, 0, c.width, c.height);
        glDepthRangef(0.0f, 1.0f);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glDisable(GL_SCISSOR_TEST);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        const GLint clear_id[4] = {-1, 0, 0, 0};
        glClearBufferiv(GL_COLOR, 0, clear_id);
        glClearBufferfv(GL_DEPTH, 0, std::array<GLfloat, 1>{1.0f}.data());
        glUseProgram(program_);
        glBindVertexArray(vao_);
        glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(pos.size() * sizeof(float)), pos.data(), GL_STREAM_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, buffers_[1]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(ids.size() * sizeof(int32_t)), ids.data(), GL_STREAM_DRAW);
        glEnableVertexAttribArray(1);
        glVertexAttribIPointer(1, 1, GL_INT, 0, nullptr);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(3 * c.tris.size()));
        std::vector<int32_t> rgba(size_t(c.width) * c.height * 4);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, c.width, c.height, GL_RGBA_INTEGER, GL_INT, rgba.data());
        if (GLenum e = glGetError(); e != GL_NO_ERROR) throw std::runtime_error(fmt::format("GL error 0x{:x}", e));
        Image<int32_t> out(c.width, c.height, -1);
        for (size_t p = 0; p < out.size(); ++p) out.pixels[p] = rgba[4 * p];
        return out;
    }

private:
    GLuint program_ = 0, vao_ = 0, fbo_ = 0;
    GLuint buffers_[2] = {}, rbs_[2] = {};
    int width_ = 0, height_ = 0;
};

GlCoverage& gl() {
    static GlCoverage g;
    return g;
}

// ---- CPU side ---------------------------------------------------------------

RasterInput input_of(const Case& c) {
    RasterInput in;
    in.width = c.width;
    in.height = c.height;
    for (const Tri& t : c.tris)
        for (const glm::vec4& v : t) {
            in.indices.push_back(uint32_t(in.clip.size()));
            in.clip.push_back(glm::dvec4(double(v.x), double(v.y), double(v.z), double(v.w)));
        }
    return in;
}

// ---- building cases -----------------------------------------------------------

// A clip-space vertex at window position (wx, wy) in pixels, depth z in NDC, w.
// Positions on a binary grid are exact in float; check_exact insists on that.
glm::vec4 at(const Case& c, double wx, double wy, double z = 0.0, double w = 1.0, bool check_exact = true) {
    const double x = (wx * 2.0 / c.width - 1.0) * w, y = (wy * 2.0 / c.height - 1.0) * w;
    const glm::vec4 v(float(x), float(y), float(z * w), float(w));
    if (check_exact && (double(v.x) != x || double(v.y) != y || double(v.w) != w))
        throw std::logic_error(fmt::format("window position ({}, {}) is not exact in float", wx, wy));
    return v;
}

Case with_reversed_winding(Case c) {
    for (Tri& t : c.tris) std::swap(t[1], t[2]);
    return c;
}

// ---- comparing ------------------------------------------------------------------

struct Diff {
    int x, y;
    int32_t gl, cpu;
};

std::vector<Diff> differences(const Image<int32_t>& gl_ids, const Image<int32_t>& cpu_ids) {
    std::vector<Diff> d;
    for (int y = 0; y < gl_ids.height; ++y)
        for (int x = 0; x < gl_ids.width; ++x)
            if (gl_ids.at(x, y) != cpu_ids.at(x, y)) d.push_back({x, y, gl_ids.at(x, y), cpu_ids.at(x, y)});
    return d;
}

std::string describe(const std::vector<Diff>& d) {
    std::string s = fmt::format("{} differing pixels (x, y: llvmpipe vs cpu):", d.size());
    for (size_t i = 0; i < d.size() && i < 64; ++i) s += fmt::format("\n  ({}, {}): {} vs {}", d[i].x, d[i].y, d[i].gl, d[i].cpu);
    return s;
}

size_t covered(const Image<int32_t>& ids) {
    size_t n = 0;
    for (int32_t v : ids.pixels) n += v >= 0;
    return n;
}

struct Compared {
    Image<int32_t> gl, cpu;
    std::vector<Diff> diffs;
};

Compared compare(const Case& c) {
    Compared r;
    r.gl = gl().draw(c);
    r.cpu = exact_coverage(input_of(c));
    r.diffs = differences(r.gl, r.cpu);
    return r;
}

// Both windings of the case must give identical coverage to llvmpipe's.
void expect_identical(const Case& c, size_t min_covered = 1) {
    for (bool reversed : {false, true}) {
        SCOPED_TRACE(reversed ? "clockwise (reversed winding)" : "as given");
        const Compared r = compare(reversed ? with_reversed_winding(c) : c);
        EXPECT_GE(covered(r.gl), min_covered) << "the case draws (almost) nothing";
        EXPECT_TRUE(r.diffs.empty()) << describe(r.diffs);
    }
}

class RasterVsLlvmpipe : public ::testing::Test {
protected:
    void SetUp() override {
        if (!llvmpipe_forced()) GTEST_SKIP() << "GLINT_GL_DRIVER=native: coverage is only defined against llvmpipe";
        try {
            gl();
        } catch (const std::exception& e) {
            FAIL() << "no llvmpipe GLES 3 context: " << e.what();
        }
    }
};

// ---- cases --------------------------------------------------------------------

TEST_F(RasterVsLlvmpipe, AxisAlignedQuadFromTwoTriangles) {
    Case c;
    // Corners on pixel corners and, in the second quad, on pixel centres (the
    // shared diagonal and the sides then run through sample points).
    c.tris.push_back({at(c, 2, 3), at(c, 14, 3), at(c, 14, 13)});
    c.tris.push_back({at(c, 2, 3), at(c, 14, 13), at(c, 2, 13)});
    c.tris.push_back({at(c, 16.5, 2.5), at(c, 29.5, 2.5), at(c, 29.5, 14.5)});
    c.tris.push_back({at(c, 16.5, 2.5), at(c, 29.5, 14.5), at(c, 16.5, 14.5)});
    // A square quad: its diagonal passes through every pixel centre on it.
    c.tris.push_back({at(c, 3.5, 17.5), at(c, 13.5, 17.5), at(c, 13.5, 27.5)});
    c.tris.push_back({at(c, 3.5, 17.5), at(c, 13.5, 27.5), at(c, 3.5, 27.5)});
    expect_identical(c, 100);
}

TEST_F(RasterVsLlvmpipe, SkewedQuadSharingDiagonal) {
    Case c;
    const glm::vec4 a = at(c, 3.25, 2.75), b = at(c, 27.125, 5.5), d = at(c, 25.5, 28.875), e = at(c, 4.375, 26.0625);
    c.tris.push_back({a, b, d});
    c.tris.push_back({a, d, e});
    // A quad whose diagonal is exactly 45 degrees through pixel centres but whose sides are not.
    expect_identical(c, 300);
}

TEST_F(RasterVsLlvmpipe, FanAroundVertexOnPixelCentre) {
    Case c;
    const double cx = 15.5, cy = 16.5;
    // Rim points on pixel centres, pixel corners and in between, all around.
    const std::array<std::array<double, 2>, 12> rim{{{28.5, 16.5},
                                                     {27, 23},
                                                     {22.5, 29.5},
                                                     {15.5, 30.5},
                                                     {8, 28},
                                                     {2.5, 22.5},
                                                     {1.5, 16.5},
                                                     {3.25, 9.75},
                                                     {8.5, 3.5},
                                                     {15.5, 1.5},
                                                     {23, 4},
                                                     {28.5, 10.5}}};
    for (size_t i = 0; i < rim.size(); ++i) {
        const auto& p = rim[i];
        const auto& q = rim[(i + 1) % rim.size()];
        c.tris.push_back({at(c, cx, cy), at(c, p[0], p[1]), at(c, q[0], q[1])});
    }
    expect_identical(c, 500);
}

// Edges through sample points: horizontal top and bottom edges, vertical left and
// right edges, each on its own so that the fill rule alone decides the ties.
TEST_F(RasterVsLlvmpipe, TopLeftTiesOnPixelCentres) {
    Case c;
    // Right angle bottom-left: horizontal bottom edge, vertical left edge.
    c.tris.push_back({at(c, 2.5, 2.5), at(c, 9.5, 2.5), at(c, 2.5, 9.5)});
    // Right angle top-right: horizontal top edge, vertical right edge.
    c.tris.push_back({at(c, 19.5, 9.5), at(c, 12.5, 9.5), at(c, 19.5, 2.5)});
    // Right angle bottom-right and top-left.
    c.tris.push_back({at(c, 29.5, 2.5), at(c, 29.5, 9.5), at(c, 22.5, 2.5)});
    c.tris.push_back({at(c, 2.5, 19.5), at(c, 2.5, 12.5), at(c, 9.5, 19.5)});
    // Apex below a horizontal top edge; apex above a horizontal bottom edge.
    c.tris.push_back({at(c, 12.5, 19.5), at(c, 16.0, 12.0), at(c, 19.5, 19.5)});
    c.tris.push_back({at(c, 22.5, 12.5), at(c, 29.5, 12.5), at(c, 26.0, 20.0)});
    // Apex left of a vertical right edge; apex right of a vertical left edge.
    c.tris.push_back({at(c, 2.0, 26.0), at(c, 9.5, 22.5), at(c, 9.5, 29.5)});
    c.tris.push_back({at(c, 12.5, 22.5), at(c, 19.0, 26.0), at(c, 12.5, 29.5)});
    // Two triangles sharing a horizontal and a vertical edge through centres.
    c.tris.push_back({at(c, 22.5, 22.5), at(c, 26.5, 22.5), at(c, 26.5, 26.5)});
    c.tris.push_back({at(c, 26.5, 26.5), at(c, 26.5, 22.5), at(c, 30.5, 26.5)});
    c.tris.push_back({at(c, 22.5, 26.5), at(c, 26.5, 26.5), at(c, 24.5, 30.5)});
    expect_identical(c, 150);
}

TEST_F(RasterVsLlvmpipe, VerticesOnPixelCorners) {
    Case c;
    c.tris.push_back({at(c, 2, 2), at(c, 10, 2), at(c, 2, 10)});
    c.tris.push_back({at(c, 20, 10), at(c, 12, 10), at(c, 20, 2)});
    c.tris.push_back({at(c, 22, 2), at(c, 30, 6), at(c, 24, 12)});
    c.tris.push_back({at(c, 2, 14), at(c, 12, 14), at(c, 7, 30)});
    c.tris.push_back({at(c, 14, 14), at(c, 30, 30), at(c, 14, 30)});
    c.tris.push_back({at(c, 14, 14), at(c, 30, 14), at(c, 30, 30)});
    expect_identical(c, 200);
}

TEST_F(RasterVsLlvmpipe, Slivers) {
    Case c;
    // Long and thin in every direction, some one sub-pixel wide.
    c.tris.push_back({at(c, 1.0, 1.25), at(c, 31.0, 2.0), at(c, 31.0, 2.5)});
    c.tris.push_back({at(c, 1.0, 4.5), at(c, 31.0, 4.5), at(c, 31.0, 4.5 + 1.0 / 256)});
    c.tris.push_back({at(c, 2.5, 6.0), at(c, 2.5 + 1.0 / 256, 30.0), at(c, 2.5, 30.0)});
    c.tris.push_back({at(c, 4.0, 6.0), at(c, 30.0, 30.0), at(c, 29.75, 30.0)});
    c.tris.push_back({at(c, 6.5, 6.5), at(c, 28.5, 28.5), at(c, 28.5 + 1.0 / 128, 28.5)});
    c.tris.push_back({at(c, 30.0, 6.0), at(c, 8.0, 29.0), at(c, 8.125, 29.0625)});
    // Zero area after snapping (collinear to 1/1024 px): nothing is drawn.
    c.tris.push_back({at(c, 10.0, 8.0), at(c, 20.0, 18.0), at(c, 15.0, 13.0 + 1.0 / 1024)});
    expect_identical(c, 40);
}

TEST_F(RasterVsLlvmpipe, SubPixelTriangles) {
    Case c;
    // One covering a pixel centre, one around a centre but missing it, one with
    // the centre exactly on its edges, and one in a pixel's corner.
    c.tris.push_back({at(c, 5.375, 5.375), at(c, 5.625, 5.4375), at(c, 5.5, 5.625)});
    c.tris.push_back({at(c, 9.5625, 9.375), at(c, 9.75, 9.625), at(c, 9.5625, 9.625)});
    c.tris.push_back({at(c, 13.5, 13.5), at(c, 13.75, 13.5), at(c, 13.5, 13.75)});
    c.tris.push_back({at(c, 17.25, 17.5), at(c, 17.5, 17.5), at(c, 17.5, 17.75)});
    c.tris.push_back({at(c, 21.0, 21.0), at(c, 21.25, 21.0), at(c, 21.0, 21.25)});
    c.tris.push_back({at(c, 25.5, 25.25), at(c, 25.75, 25.5), at(c, 25.5, 25.75)});
    expect_identical(c, 2);
}

// Vertices off the 1/256 px grid: below, at and above half a sub-pixel. Vertical
// and horizontal edges near pixel centres make the snapped position visible.
TEST_F(RasterVsLlvmpipe, SnappingBetweenSubPixelPositions) {
    Case c;
    const double s = 1.0 / 256;
    const std::array<double, 5> offsets{0.25 * s, 0.375 * s, 0.625 * s, 0.75 * s, -0.25 * s};
    double x = 1.5;
    for (double o : offsets) {
        // A left edge and a bottom edge o away from the sample points.
        c.tris.push_back({at(c, x + o, 1.5 + o), at(c, x + 4 + o, 1.5 + o), at(c, x + o, 5.5 + o)});
        // A right edge and a top edge.
        c.tris.push_back({at(c, x + 4 + o, 12.5 + o), at(c, x + o, 12.5 + o), at(c, x + 4 + o, 8.5 + o)});
        x += 6;
    }
    // Sloped edges through centres, nudged by fractions of a sub-pixel.
    c.tris.push_back({at(c, 1.5 + 0.25 * s, 15.5), at(c, 12.5, 15.5 + 0.75 * s), at(c, 6.5 - 0.375 * s, 28.5 + 0.625 * s)});
    c.tris.push_back({at(c, 16.5 - 0.75 * s, 15.5 + 0.375 * s), at(c, 30.5 + 0.25 * s, 18.5), at(c, 20.5, 30.5 - 0.625 * s)});
    expect_identical(c, 100);
}

// Exactly half a sub-pixel: the rounding rule for ties decides.
TEST_F(RasterVsLlvmpipe, SnappingTiesAtHalfSubPixel) {
    Case c;
    const double h = 0.5 / 256;
    double x = 1.5;
    for (double o : {h, -h, 3 * h, -3 * h}) {
        c.tris.push_back({at(c, x + o, 1.5 + o), at(c, x + 4 + o, 1.5 + o), at(c, x + o, 5.5 + o)});
        c.tris.push_back({at(c, x + 4 + o, 12.5 + o), at(c, x + o, 12.5 + o), at(c, x + 4 + o, 8.5 + o)});
        x += 7;
    }
    expect_identical(c, 50);
}

// Clip-space positions with w != 1 that need no clipping.
TEST_F(RasterVsLlvmpipe, PerspectiveDivideOnly) {
    Case c;
    c.tris.push_back({at(c, 2.5, 2.5, 0.25, 2.0), at(c, 28.5, 4.0, -0.5, 0.5), at(c, 14.0, 29.5, 0.75, 4.0)});
    c.tris.push_back({at(c, 30.0, 30.0, 0.1, 8.0, false), at(c, 20.0, 30.0, 0.2, 0.125), at(c, 30.0, 20.5, 0.3, 0.25, false)});
    expect_identical(c, 200);
}

TEST_F(RasterVsLlvmpipe, TriangleCrossingNearPlane) {
    Case c;
    // Clip-space positions directly: C is behind the near plane (z < -w, w small).
    c.tris.push_back({glm::vec4(-0.75f, -0.8125f, 0.5f, 1.0f), glm::vec4(0.6875f, -0.625f, 0.25f, 1.0f),
                      glm::vec4(0.03125f, 0.1875f, -0.75f, 0.25f)});
    // Two vertices behind the near plane.
    c.tris.push_back({glm::vec4(-0.9f, 0.9f, 0.6f, 1.0f), glm::vec4(0.2f, 0.05f, -0.7f, 0.3f),
                      glm::vec4(0.9f, 0.25f, -0.45f, 0.2f)});
    expect_identical(c, 100);
}

TEST_F(RasterVsLlvmpipe, TriangleCrossingFarPlane) {
    Case c;
    c.tris.push_back({glm::vec4(-0.875f, -0.875f, 0.5f, 1.0f), glm::vec4(0.9375f, -0.5f, 2.5f, 2.0f),
                      glm::vec4(-0.25f, 0.875f, 1.7f, 1.5f)});
    c.tris.push_back({glm::vec4(0.3f, 0.95f, 0.1f, 1.0f), glm::vec4(0.95f, 0.1f, 1.2f, 1.0f),
                      glm::vec4(0.9f, 0.9f, 0.97f, 1.0f)});
    expect_identical(c, 100);
}

// Larger than the viewport on every side: the x/y clip (or guard band) is used.
TEST_F(RasterVsLlvmpipe, TrianglesBeyondTheViewport) {
    {
        Case c;
        c.tris.push_back({at(c, -40.25, -3.5), at(c, 70.5, 12.75), at(c, 10.125, 90.0)});
        expect_identical(c, 300);
    }
    {
        Case c;
        c.tris.push_back({at(c, 31.0, -2.0), at(c, 40.0, 40.0), at(c, 25.5, 33.0)});
        expect_identical(c, 10);
    }
    {
        Case c;  // far outside any guard band
        c.tris.push_back({at(c, -30000.0, 3.25), at(c, 20.5, -50000.0), at(c, 29.75, 30.5)});
        expect_identical(c, 10);
    }
}

TEST_F(RasterVsLlvmpipe, ExploreRandomNearFar) {
    Case c;
    std::mt19937 rng(7u);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), wd(0.05f, 2.0f);
    for (int i = 0; i < 60; ++i) {
        Tri t;
        for (glm::vec4& v : t) {
            const float w = wd(rng);
            v = glm::vec4(1.5f * u(rng) * w, 1.5f * u(rng) * w, 2.0f * u(rng) * w, w);
        }
        c.tris.push_back(t);
    }
    for (bool reversed : {false, true}) {
        const Compared r = compare(reversed ? with_reversed_winding(c) : c);
        EXPECT_TRUE(r.diffs.empty()) << describe(r.diffs);
    }
    for (size_t i = 0; i < c.tris.size(); ++i) {
        Case one;
        one.tris = {c.tris[i]};
        const Compared r = compare(one);
        EXPECT_TRUE(r.diffs.empty()) << i << ": " << describe(r.diffs);
    }
}

// ~200 small overlapping triangles with depth, random float positions and z.
TEST_F(RasterVsLlvmpipe, RandomSmallTrianglesWithDepth) {
    Case c;
    c.width = c.height = 64;
    std::mt19937 rng(20240611u);
    std::uniform_real_distribution<float> centre(-2.0f, 66.0f), offset(-5.0f, 5.0f), depth(-0.95f, 0.95f);
    for (int i = 0; i < 200; ++i) {
        const float cx = centre(rng), cy = centre(rng);
        Tri t;
        for (glm::vec4& v : t) {
            const float wx = cx + offset(rng), wy = cy + offset(rng);
            v = glm::vec4(wx / 32.0f - 1.0f, wy / 32.0f - 1.0f, depth(rng), 1.0f);
        }
        c.tris.push_back(t);
    }
    expect_identical(c, 1000);
}

int32_t solo(const Case& c, int32_t id, int x, int y, bool use_gl) {
    Case one;
    one.width = c.width;
    one.height = c.height;
    one.tris = {c.tris[size_t(id)]};
    return use_gl ? gl().draw(one).at(x, y) : exact_coverage(input_of(one)).at(x, y);
}
double cpu_depth(const Case& c, int32_t id, int x, int y) {
    Case one;
    one.width = c.width;
    one.height = c.height;
    one.tris = {c.tris[size_t(id)]};
    const RasterResult rr = rasterise(input_of(one));
    const size_t p = rr.pixel(x, y);
    double depth = -1;
    for (uint32_t q = rr.first[p]; q < rr.first[p + 1]; ++q) depth = rr.candidates[q].depth;
    return depth;
}
std::string clipinfo(const Tri& t) {
    std::string s;
    for (auto& v : t) {
        if (v.z < -v.w) s += "N";
        else if (v.z > v.w) s += "F";
        else if (std::abs(v.x) > v.w || std::abs(v.y) > v.w) s += "X";
        else s += ".";
    }
    return s;
}
// Emulation of llvmpipe's float32 front end (Mesa draw module + lp_setup):
// cliptest, do_clip_tri with no guard band, viewport transform, snapping.
struct Emulated {
    RasterInput input;
    std::vector<int32_t> source;  // per emitted triangle
};

struct EVert {
    glm::vec4 clip;
    glm::vec3 win;
};

glm::vec3 viewport(const Case& c, const glm::vec4& p, bool fma) {
    const float oow = 1.0f / p.w;
    const float sx = float(c.width) * 0.5f, sy = float(c.height) * 0.5f;
    if (fma) return {std::fmaf(p.x * oow, sx, sx), std::fmaf(p.y * oow, sy, sy), std::fmaf(p.z * oow, 0.5f, 0.5f)};
    return {p.x * oow * sx + sx, p.y * oow * sy + sy, p.z * oow * 0.5f + 0.5f};
}

float clipdist(const glm::vec4& p, int plane) {
    static const float planes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1}};
    const float* q = planes[plane];
    return p.x * q[0] + p.y * q[1] + p.z * q[2] + p.w * q[3];
}

unsigned clipmask(const glm::vec4& p) {
    unsigned m = 0;
    if (p.x > p.w) m |= 1;
    if (0.0f > p.x + p.w) m |= 2;
    if (p.y > p.w) m |= 4;
    if (0.0f > p.y + p.w) m |= 8;
    if (0.0f > p.z + p.w) m |= 16;
    if (p.z > p.w) m |= 32;
    return m;
}

Emulated emulate_llvmpipe(const Case& c, bool fma = false) {
    Emulated e;
    e.input.width = c.width;
    e.input.height = c.height;
    auto emit = [&](const EVert& a, const EVert& b, const EVert& d, int32_t src) {
        for (const EVert* v : {&a, &b, &d}) {
            // lp_setup snaps (x - 0.5) * 256 in float, rounding to nearest even; the CPU
            // snaps x * 256 with llround. Where they would differ, move the position just
            // inside llvmpipe's cell; elsewhere keep the unsnapped float position, which
            // both use for interpolating depth.
            auto fix = [](float w) {
                const double target = double(std::nearbyintf((w - 0.5f) * 256.0f)) + 128.0;
                const double s = double(w) * 256.0;
                if (double(std::llround(s)) == target) return double(w);
                return (s > target ? target + 0.5 - 0x1p-20 : target - 0.5 + 0x1p-20) / 256.0;
            };
            const double wx = fix(v->win.x), wy = fix(v->win.y);
            e.input.indices.push_back(uint32_t(e.input.clip.size()));
            e.input.clip.push_back(glm::dvec4(wx * 2.0 / c.width - 1.0, wy * 2.0 / c.height - 1.0, 2.0 * double(v->win.z) - 1.0, 1.0));
        }
        e.source.push_back(src);
    };
    for (size_t t = 0; t < c.tris.size(); ++t) {
        std::vector<EVert> poly;
        unsigned mask = 0;
        for (const glm::vec4& p : c.tris[t]) {
            poly.push_back({p, viewport(c, p, fma)});
            mask |= clipmask(p);
        }
        while (mask && poly.size() >= 3) {
            const int plane = __builtin_ctz(mask);
            mask &= ~(1u << plane);
            std::vector<EVert> out;
            EVert prev = poly[0];
            float dp_prev = clipdist(prev.clip, plane);
            poly.push_back(poly[0]);
            for (size_t i = 1; i < poly.size(); ++i) {
                const EVert& v = poly[i];
                const float dp = clipdist(v.clip, plane);
                if (dp_prev >= 0.0f) out.push_back(prev);
                if (dp * dp_prev <= 0.0f && dp - dp_prev != 0.0f) {
                    const EVert *o, *in;
                    float tt;
                    if (dp < 0.0f) { tt = dp / (dp - dp_prev); o = &v; in = &prev; }
                    else { tt = dp_prev / (dp_prev - dp); o = &prev; in = &v; }
                    EVert n;
                    for (int k = 0; k < 4; ++k) n.clip[k] = o->clip[k] + tt * (in->clip[k] - o->clip[k]);
                    const float oow = 1.0f / n.clip.w;
                    const float sx = float(c.width) * 0.5f, sy = float(c.height) * 0.5f;
                    n.win = {n.clip.x * oow * sx + sx, n.clip.y * oow * sy + sy, n.clip.z * oow * 0.5f + 0.5f};
                    out.push_back(n);
                }
                prev = v;
                dp_prev = dp;
            }
            poly = out;
        }
        for (size_t i = 2; i < poly.size(); ++i) emit(poly[i - 1], poly[i], poly[0], int32_t(t));
    }
    return e;
}

Image<int32_t> emulated_coverage(const Case& c, bool fma = false) {
    const Emulated e = emulate_llvmpipe(c, fma);
    Image<int32_t> ids = exact_coverage(e.input);
    for (int32_t& v : ids.pixels)
        if (v >= 0) v = e.source[size_t(v)];
    return ids;
}

// Near/far clipping in double; returns min distance (in sub-pixels) of a new vertex's window coordinate*256 to a .5 boundary.
double tie_distance(const Case& c, const Tri& t) {
    std::vector<glm::dvec4> poly;
    for (auto& v : t) poly.push_back(glm::dvec4(v));
    std::vector<bool> fresh(3, false);
    for (int plane = 0; plane < 2; ++plane) {
        std::vector<glm::dvec4> out;
        std::vector<bool> of;
        auto d = [&](const glm::dvec4& p) { return plane == 0 ? p.z + p.w : p.w - p.z; };
        for (size_t i = 0; i < poly.size(); ++i) {
            const auto &A = poly[i], &B = poly[(i + 1) % poly.size()];
            const double da = d(A), db = d(B);
            if (da >= 0) { out.push_back(A); of.push_back(fresh[i]); }
            if ((da >= 0) != (db >= 0)) { out.push_back(A + (da / (da - db)) * (B - A)); of.push_back(true); }
        }
        poly = out;
        fresh = of;
    }
    double best = 1e9;
    for (size_t i = 0; i < poly.size(); ++i) {
        if (!fresh[i]) continue;
        const double wx = (poly[i].x / poly[i].w + 1) * 0.5 * c.width * 256, wy = (poly[i].y / poly[i].w + 1) * 0.5 * c.height * 256;
        for (double s : {wx, wy}) best = std::min(best, std::abs(s - std::floor(s) - 0.5));
    }
    return best;
}
void analyse(const Case& c, const std::vector<Diff>& diffs) {
    for (const Diff& d : diffs) {
        bool depth_order = d.gl >= 0 && d.cpu >= 0;
        for (int32_t id : {d.gl, d.cpu})
            if (id >= 0 && !(solo(c, id, d.x, d.y, true) == 0 && solo(c, id, d.x, d.y, false) == 0)) depth_order = false;
        if (depth_order) {
            const double a = cpu_depth(c, d.gl, d.x, d.y) * 16777215.0, b = cpu_depth(c, d.cpu, d.x, d.y) * 16777215.0;
            std::printf("A px (%d,%d) gl %d cpu %d d24 %.4f %.4f diff %.4f  %s %s\n", d.x, d.y, d.gl, d.cpu, a, b, a - b,
                        clipinfo(c.tris[size_t(d.gl)]).c_str(), clipinfo(c.tris[size_t(d.cpu)]).c_str());
        } else {
            std::string line = fmt::format("B px ({},{}) gl {} cpu {}:", d.x, d.y, d.gl, d.cpu);
            for (int32_t id : {d.gl, d.cpu}) {
                if (id < 0) continue;
                line += fmt::format(" [tri {} solo gl {} cpu {} clip {} tie {:.3g}]", id, solo(c, id, d.x, d.y, true),
                                    solo(c, id, d.x, d.y, false), clipinfo(c.tris[size_t(id)]), tie_distance(c, c.tris[size_t(id)]));
            }
            std::printf("%s\n", line.c_str());
        }
    }
}

bool kFma = std::getenv("FMA") != nullptr;
struct Classified {
    size_t flips = 0, coverage = 0;
    double max_flip = 0;
};
Classified classify(const Case& c, const std::vector<Diff>& diffs, bool model_is_emu) {
    Classified k;
    for (const Diff& d : diffs) {
        bool flip = d.gl >= 0 && d.cpu >= 0;
        for (int32_t id : {d.gl, d.cpu}) {
            if (id < 0) continue;
            Case one = c;
            one.tris = {c.tris[size_t(id)]};
            const int32_t g = gl().draw(one).at(d.x, d.y);
            const int32_t m = model_is_emu ? emulated_coverage(one, kFma).at(d.x, d.y) : exact_coverage(input_of(one)).at(d.x, d.y);
            if (g != 0 || m != 0) flip = false;
            if (model_is_emu && g != m) {
                std::printf("EMUCOV px (%d,%d) tri %d gl %d emu %d raw %d clip %s mask", d.x, d.y, id, g, m, exact_coverage(input_of(one)).at(d.x, d.y), clipinfo(one.tris[0]).c_str());
                for (auto& v : one.tris[0]) std::printf(" %u", clipmask(v));
                const Emulated e1 = emulate_llvmpipe(one);
                std::printf(" d24 %.4f", cpu_depth(one, 0, d.x, d.y) * 16777215.0);
                // perturbation: nudge each emitted coordinate by k float ulps, see if coverage then matches GL
                int explained = 0;
                for (size_t vi = 0; vi < e1.input.clip.size() && !explained; ++vi)
                    for (int axis = 0; axis < 2 && !explained; ++axis)
                        for (int k2 : {-4, -3, -2, -1, 1, 2, 3, 4}) {
                            Emulated e2 = e1;
                            double& q = e2.input.clip[vi][axis];
                            const float win = float((q + 1) * 32);
                            float w2 = win;
                            for (int st = 0; st < std::abs(k2); ++st) w2 = std::nextafterf(w2, k2 > 0 ? 1e9f : -1e9f);
                            const double target = double(std::nearbyintf((w2 - 0.5f) * 256.0f)) + 128.0;
                            q = ((target) / 256.0) / 32 - 1;
                            (void)win;
                            Image<int32_t> ids = exact_coverage(e2.input);
                            const int32_t got = ids.at(d.x, d.y) >= 0 ? 0 : -1;
                            if (got == g) { explained = k2; std::printf(" [explained: vertex %zu axis %d by %d ulp]", vi, axis, k2); break; }
                        }
                std::printf("\n   emitted:");
                for (auto& v : e1.input.clip) std::printf(" (%.9f,%.9f)", (v.x + 1) * 32 * 256, (v.y + 1) * 32 * 256);
                std::printf("\n");
            }
        }
        if (flip && model_is_emu && std::abs(cpu_depth(c, d.gl, d.x, d.y) - cpu_depth(c, d.cpu, d.x, d.y)) * 16777215.0 > 100) {
            const Emulated e = emulate_llvmpipe(c);
            const RasterResult rr = rasterise(e.input);
            const size_t p = rr.pixel(d.x, d.y);
            std::printf("BIG px (%d,%d) gl %d emu %d rawdepths %.9f %.9f; emu candidates:", d.x, d.y, d.gl, d.cpu, cpu_depth(c, d.gl, d.x, d.y), cpu_depth(c, d.cpu, d.x, d.y));
            for (uint32_t q = rr.first[p]; q < rr.first[p + 1]; ++q) std::printf(" [src %d depth %.9f]", e.source[rr.candidates[q].triangle], rr.candidates[q].depth);
            std::printf("\n");
            Case one = c;
            one.tris = {c.tris[size_t(d.gl)]};
            const Emulated e1 = emulate_llvmpipe(one);
            std::printf("   solo emitted %zu:", e1.source.size());
            for (auto& v : e1.input.clip) std::printf(" (%.6f,%.6f,%.6f)", v.x, v.y, v.z);
            std::printf("\n   combined emitted:");
            for (size_t q = 0; q < e.source.size(); ++q)
                if (e.source[q] == d.gl)
                    for (int k2 = 0; k2 < 3; ++k2) { auto& v = e.input.clip[e.input.indices[3 * q + k2]]; std::printf(" (%.6f,%.6f,%.6f)", v.x, v.y, v.z); }
            std::printf("\n");
            const RasterResult r1 = rasterise(e1.input);
            for (uint32_t q = r1.first[p]; q < r1.first[p + 1]; ++q) std::printf("   solo cand depth %.9f\n", r1.candidates[q].depth);
        }
        if (flip) {
            ++k.flips;
            k.max_flip = std::max(k.max_flip, std::abs(cpu_depth(c, d.gl, d.x, d.y) - cpu_depth(c, d.cpu, d.x, d.y)) * 16777215.0);
        } else {
            ++k.coverage;
        }
    }
    return k;
}

TEST_F(RasterVsLlvmpipe, ExploreMany) {
    for (int mode = 0; mode < 4; ++mode) {
        Classified raw, emu;
        size_t px = 0;
        for (unsigned seed = 1; seed <= 100; ++seed) {
            Case c;
            c.width = c.height = 64;
            std::mt19937 rng(seed * 7 + mode);
            std::uniform_real_distribution<float> u(-1.0f, 1.0f), wd(0.05f, 2.0f), off(-6.0f, 6.0f);
            for (int i = 0; i < 100; ++i) {
                Tri t;
                const float cx = u(rng), cy = u(rng);
                for (glm::vec4& v : t) {
                    const float w = wd(rng);
                    if (mode == 0) v = glm::vec4(u(rng) * w, u(rng) * w, 2.0f * u(rng) * w, w);
                    else if (mode == 1) v = glm::vec4(1.5f * u(rng) * w, 1.5f * u(rng) * w, 2.0f * u(rng) * w, w);
                    else if (mode == 2) v = glm::vec4(cx + off(rng) / 32, cy + off(rng) / 32, u(rng), 1.0f);
                    else v = glm::vec4((cx + off(rng) / 32) * w, (cy + off(rng) / 32) * w, 0.9f * u(rng) * w, w);
                }
                c.tris.push_back(t);
            }
            const Image<int32_t> g = gl().draw(c);
            px += covered(g);
            const Classified a = classify(c, differences(g, exact_coverage(input_of(c))), false);
            const Classified b = classify(c, differences(g, emulated_coverage(c, kFma)), true);
            raw.flips += a.flips; raw.coverage += a.coverage; raw.max_flip = std::max(raw.max_flip, a.max_flip);
            emu.flips += b.flips; emu.coverage += b.coverage; emu.max_flip = std::max(emu.max_flip, b.max_flip);
        }
        std::printf("mode %d px %zu | raw: coverage %zu flips %zu max %.3f | emu: coverage %zu flips %zu max %.3f\n", mode, px,
                    raw.coverage, raw.flips, raw.max_flip, emu.coverage, emu.flips, emu.max_flip);
    }
}

TEST_F(RasterVsLlvmpipe, ExploreGuard) {
    for (unsigned seed = 1; seed <= 40; ++seed) {
        Case c;
        c.width = c.height = 32;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        for (int i = 0; i < 30; ++i) {
            Tri t;
            for (glm::vec4& v : t) v = glm::vec4(4.0f * u(rng), 4.0f * u(rng), 0.0f, 1.0f);
            Case one = c;
            one.tris = {t};
            const auto d = differences(gl().draw(one), exact_coverage(input_of(one)));
            if (!d.empty()) {
                std::printf("GUARD seed %u tri %d: %zu diffs first (%d,%d) gl %d cpu %d emu %d:", seed, i, d.size(), d[0].x, d[0].y, d[0].gl, d[0].cpu, emulated_coverage(one).at(d[0].x, d[0].y));
                for (auto& v : t) std::printf(" (%a, %a)", v.x, v.y);
                std::printf("  = px");
                for (auto& v : t) std::printf(" (%.9g, %.9g)", (v.x + 1) * 16, (v.y + 1) * 16);
                std::printf("\n");
            }
        }
    }
}

TEST_F(RasterVsLlvmpipe, ExploreFarDepth) {
    Case c;
    c.tris.push_back({glm::vec4(-0.9f, -0.9f, 1.0f, 1.0f), glm::vec4(-0.1f, -0.9f, 1.0f, 1.0f), glm::vec4(-0.5f, -0.1f, 1.0f, 1.0f)});
    const float z = 1.0f - 0x1p-23f;
    c.tris.push_back({glm::vec4(0.1f, 0.1f, z, 1.0f), glm::vec4(0.9f, 0.1f, z, 1.0f), glm::vec4(0.5f, 0.9f, z, 1.0f)});
    const float z2 = 1.0f - 0x1p-24f;
    c.tris.push_back({glm::vec4(0.1f, -0.9f, z2, 1.0f), glm::vec4(0.9f, -0.9f, z2, 1.0f), glm::vec4(0.5f, -0.1f, z2, 1.0f)});
    const Compared r = compare(c);
    std::printf("FAR gl covered %zu cpu covered %zu diffs %zu\n", covered(r.gl), covered(r.cpu), r.diffs.size());
    for (int t = 0; t < 3; ++t) { size_t n = 0; for (auto v : r.gl.pixels) n += v == t; std::printf("  tri %d gl px %zu\n", t, n); }
}

}  // namespace
}  // namespace glint
