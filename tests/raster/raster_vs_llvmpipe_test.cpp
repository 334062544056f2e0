// glint::exact_coverage against llvmpipe, pixel by pixel. Each case is a set of
// triangles given as float clip-space positions; GL draws them in order (one id
// per triangle into an R32I target, depth LESS into a 24-bit buffer cleared to
// 1.0, as glint's own renderer does) and the CPU rasterises the very same float
// values, widened to double.
//
// Most cases must match exactly. Four differences between the CPU rasteriser and
// llvmpipe are known (see the KnownDifference tests): each has a test that pins
// llvmpipe's behaviour down with a precise model and shows the CPU differing.
// When harness/reference/rasteriser.cpp gets the fix, that test fails and asks
// for its flag below to be set, which makes the CPU comparison exact again.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gl/egl_context.hpp"
#include "reference/rasteriser.hpp"
#include "util/image.hpp"

namespace glint {
namespace {

// Known differences of rasteriser.cpp from llvmpipe; set each to true once fixed.
// 1. Snapping ties: std::llround rounds x.5 sub-pixels away from zero, llvmpipe
//    (_mm_cvtps_epi32 / lrintf) to even. Fix: std::llrint.
constexpr bool kFixedSnappingTies = true;
// 2. No guard band: llvmpipe runs Mesa's draw module with guard-band clipping off
//    and clips x and y at the viewport; the new vertices are snapped like any
//    other, so near the viewport's sides the visible edges differ from the
//    CPU's (whose x/y planes sit at +-2^20 / max(W, H) * w) by up to half a
//    sub-pixel. Fix: clip x, y at +-w (guard 1.0).
constexpr bool kFixedGuardBand = true;
// 3. Equal depths: a constant-depth triangle's depth, interpolated as
//    l0*z0 + l1*z1 + l2*z2, is not exactly z; at window z 0.5 (NDC z 0) the 24-bit
//    value z * (2^24 - 1) is a rounding tie, so coplanar triangles get depths one
//    apart and the later one can win. Fix: z0 + l1*(z1 - z0) + l2*(z2 - z0).
constexpr bool kFixedEqualDepth = true;
// 4. Depth 1.0: a fragment whose 24-bit depth is 0xffffff fails GL_LESS against
//    the buffer's clear value 1.0, so GL draws nothing there; the CPU draws it.
//    Fix: a fragment is exact only when its 24-bit depth is below 0xffffff.
constexpr bool kFixedDepthOne = true;

using Tri = std::array<glm::vec4, 3>;

struct Case {
    int width = 32;
    int height = 32;
    std::vector<Tri> tris;
};

// ---- GL side ------------------------------------------------------------------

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

// Draws every triangle of a case, in order, into an R32I + DEPTH24 target and reads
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
        const GLfloat clear_depth = 1.0f;
        glClearBufferiv(GL_COLOR, 0, clear_id);
        glClearBufferfv(GL_DEPTH, 0, &clear_depth);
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
        std::vector<int32_t> rgba(size_t(c.width) * size_t(c.height) * 4);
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

// ---- CPU side -----------------------------------------------------------------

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

Image<int32_t> cpu_coverage(const Case& c) { return exact_coverage(input_of(c)); }

// ---- building cases -------------------------------------------------------------

// A clip-space vertex at window position (wx, wy) in pixels, NDC depth z, and w.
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

Case only(const Case& c, size_t t) {
    Case one = c;
    one.tris = {c.tris[t]};
    return one;
}

// ---- comparing --------------------------------------------------------------------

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

std::string describe(const std::vector<Diff>& d, const char* other = "cpu", size_t listed = 40) {
    std::string s = fmt::format("{} differing pixels (x, y: llvmpipe vs {}):", d.size(), other);
    for (size_t i = 0; i < d.size() && i < listed; ++i) s += fmt::format("\n  ({}, {}): {} vs {}", d[i].x, d[i].y, d[i].gl, d[i].cpu);
    return s;
}

size_t covered(const Image<int32_t>& ids) {
    return size_t(std::count_if(ids.pixels.begin(), ids.pixels.end(), [](int32_t v) { return v >= 0; }));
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

// Both windings of the case must give exactly llvmpipe's coverage.
void expect_identical(const Case& c, size_t min_covered = 1) {
    for (bool reversed : {false, true}) {
        SCOPED_TRACE(reversed ? "reversed winding" : "as given");
        const Case k = reversed ? with_reversed_winding(c) : c;
        const Image<int32_t> g = gl().draw(k);
        EXPECT_GE(covered(g), min_covered) << "the case draws (almost) nothing";
        const auto d = differences(g, cpu_coverage(k));
        EXPECT_TRUE(d.empty()) << describe(d);
    }
}

// For a known difference: while unfixed the CPU must still differ (the test shows
// the bug; when it stops differing, set the flag), once fixed it must match.
void expect_known_difference(bool fixed, const char* flag, const std::vector<Diff>& cpu_diffs) {
    if (fixed) {
        EXPECT_TRUE(cpu_diffs.empty()) << describe(cpu_diffs);
    } else {
        EXPECT_FALSE(cpu_diffs.empty()) << "the CPU rasteriser now matches llvmpipe here: set " << flag << " = true";
        std::printf("[ known    ] %s unset: the CPU differs from llvmpipe at %s\n", flag, describe(cpu_diffs, "cpu", 4).c_str());
    }
}

// ---- models of llvmpipe ------------------------------------------------------------

// The case with every window coordinate that lies exactly half-way between two
// sub-pixel positions moved onto one of them, by the given rule (w = 1 only).
enum class Tie { even, away_from_zero, down };

Case with_ties_rounded(const Case& c, Tie rule) {
    Case out = c;
    for (Tri& t : out.tris)
        for (glm::vec4& v : t) {
            if (v.w != 1.0f) throw std::logic_error("with_ties_rounded needs w = 1");
            for (int axis = 0; axis < 2; ++axis) {
                const double size = axis == 0 ? c.width : c.height;
                const double s = (double(v[axis]) + 1.0) * 0.5 * size * 256.0;  // exact
                if (s - std::floor(s) != 0.5) continue;
                const double r = rule == Tie::even ? std::nearbyint(s) : rule == Tie::away_from_zero ? std::round(s) : std::ceil(s - 0.5);
                const double ndc = r / 256.0 * 2.0 / size - 1.0;
                v[axis] = float(ndc);
                if (double(v[axis]) != ndc) throw std::logic_error("rounded tie is not exact in float");
            }
        }
    return out;
}

// GL_LESS with equal depths everywhere: the first triangle drawn that owns the sample.
Image<int32_t> draw_order_model(const Case& c) {
    Image<int32_t> out(c.width, c.height, -1);
    for (size_t t = c.tris.size(); t-- > 0;) {
        const Image<int32_t> one = cpu_coverage(only(c, t));
        for (size_t p = 0; p < out.size(); ++p)
            if (one.pixels[p] >= 0) out.pixels[p] = int32_t(t);
    }
    return out;
}

// llvmpipe's float32 front end, from Mesa's draw module and lp_setup: the
// cliptest, do_clip_tri against x, y (no guard band), near and far in plane
// order, the viewport transform, the fan of the clipped polygon, and the
// snapping of (x - 0.5) * 256 to nearest even. Its output triangles are handed
// to the CPU rasteriser as w = 1 positions it snaps to the same sub-pixels.
struct EVert {
    glm::vec4 clip;
    glm::vec3 win;
};

glm::vec3 viewport(const Case& c, const glm::vec4& p) {
    const float oow = 1.0f / p.w;
    const float sx = float(c.width) * 0.5f, sy = float(c.height) * 0.5f;
    return {p.x * oow * sx + sx, p.y * oow * sy + sy, p.z * oow * 0.5f + 0.5f};
}

float clip_distance(const glm::vec4& p, int plane) {
    static const float planes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1}};
    const float* q = planes[plane];
    return p.x * q[0] + p.y * q[1] + p.z * q[2] + p.w * q[3];
}

unsigned clip_mask(const glm::vec4& p) {
    return (p.x > p.w ? 1u : 0u) | (0.0f > p.x + p.w ? 2u : 0u) | (p.y > p.w ? 4u : 0u) | (0.0f > p.y + p.w ? 8u : 0u) |
           (0.0f > p.z + p.w ? 16u : 0u) | (p.z > p.w ? 32u : 0u);
}

Image<int32_t> llvmpipe_front_end_model(const Case& c) {
    RasterInput in;
    in.width = c.width;
    in.height = c.height;
    std::vector<int32_t> source;
    // Keeps the unsnapped float position (depth interpolation uses it) unless the
    // CPU's llround would snap it elsewhere than llvmpipe does.
    const auto snapped_like_llvmpipe = [](float w) {
        const double target = double(std::nearbyintf((w - 0.5f) * 256.0f)) + 128.0;
        const double s = double(w) * 256.0;
        if (double(std::llround(s)) == target) return double(w);
        return (s > target ? target + 0.5 - 0x1p-20 : target - 0.5 + 0x1p-20) / 256.0;
    };
    const auto emit = [&](const EVert& a, const EVert& b, const EVert& d, size_t src) {
        for (const EVert* v : {&a, &b, &d}) {
            const double wx = snapped_like_llvmpipe(v->win.x), wy = snapped_like_llvmpipe(v->win.y);
            in.indices.push_back(uint32_t(in.clip.size()));
            in.clip.push_back(glm::dvec4(wx * 2.0 / c.width - 1.0, wy * 2.0 / c.height - 1.0, 2.0 * double(v->win.z) - 1.0, 1.0));
        }
        source.push_back(int32_t(src));
    };
    for (size_t t = 0; t < c.tris.size(); ++t) {
        std::vector<EVert> poly;
        unsigned mask = 0, all = ~0u;
        for (const glm::vec4& p : c.tris[t]) {
            poly.push_back({p, viewport(c, p)});
            mask |= clip_mask(p);
            all &= clip_mask(p);
        }
        if (all) continue;  // entirely outside one plane
        while (mask && poly.size() >= 3) {
            const int plane = __builtin_ctz(mask);
            mask &= ~(1u << plane);
            std::vector<EVert> out;
            EVert prev = poly[0];
            float dp_prev = clip_distance(prev.clip, plane);
            poly.push_back(poly[0]);
            for (size_t i = 1; i < poly.size(); ++i) {
                const EVert& v = poly[i];
                const float dp = clip_distance(v.clip, plane);
                if (dp_prev >= 0.0f) out.push_back(prev);
                if (dp * dp_prev <= 0.0f && dp - dp_prev != 0.0f) {
                    // interp(): new = out + t * (in - out), t measured from the outside vertex.
                    const bool leaving = dp < 0.0f;
                    const float tt = leaving ? dp / (dp - dp_prev) : dp_prev / (dp_prev - dp);
                    const EVert& o = leaving ? v : prev;
                    const EVert& n = leaving ? prev : v;
                    EVert x;
                    for (int k = 0; k < 4; ++k) x.clip[k] = o.clip[k] + tt * (n.clip[k] - o.clip[k]);
                    x.win = viewport(c, x.clip);
                    out.push_back(x);
                }
                prev = v;
                dp_prev = dp;
            }
            poly = out;
        }
        for (size_t i = 2; i < poly.size(); ++i) emit(poly[i - 1], poly[i], poly[0], t);
    }
    Image<int32_t> ids = exact_coverage(in);
    for (int32_t& v : ids.pixels)
        if (v >= 0) v = source[size_t(v)];
    return ids;
}

// ---- explaining a difference ----------------------------------------------------------

// Float32 precision: does moving one input coordinate (x, y, z or w of one vertex)
// of one of the two triangles involved by at most max_ulps float ulps make
// `coverage` (the CPU rasteriser, or a model) give the sample to llvmpipe's
// triangle? Then the sample's owner is decided below llvmpipe's float32 arithmetic.
using CoverageFn = std::function<Image<int32_t>(const Case&)>;

bool float_sensitive(const Case& c, const Diff& d, const CoverageFn& coverage, int max_ulps = 4) {
    for (int32_t id : {d.gl, d.cpu}) {
        if (id < 0) continue;
        for (int v = 0; v < 3; ++v)
            for (int k = 0; k < 4; ++k)
                for (float dir : {-INFINITY, INFINITY}) {
                    Case p = c;
                    float& f = p.tris[size_t(id)][size_t(v)][k];
                    for (int n = 1; n <= max_ulps; ++n) {
                        f = std::nextafter(f, dir);
                        if (coverage(p).at(d.x, d.y) == d.gl) return true;
                    }
                }
    }
    return false;
}

// Known difference 4: the CPU's winner has 24-bit depth 0xffffff, which GL_LESS
// against the cleared 1.0 rejects.
bool winner_at_depth_one(const Case& c, const Diff& d) {
    if (d.cpu < 0) return false;
    const RasterResult r = rasterise(input_of(c));
    const size_t p = r.pixel(d.x, d.y);
    if (!r.has_winner[p]) return false;
    const double depth = std::clamp(r.candidates[r.first[p]].depth, 0.0, 1.0);
    return std::llround(depth * 16777215.0) >= 16777215;
}

// ---- exact cases ---------------------------------------------------------------------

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

// ---- known differences ---------------------------------------------------------------

// Window coordinates exactly half-way between two sub-pixel positions. llvmpipe
// rounds them to even; the CPU (std::llround) away from zero.
TEST_F(RasterVsLlvmpipe, KnownDifference_SnappingTiesRoundToEven) {
    Case c;
    const double s = 1.0 / 256, h = 0.5 * s;
    // Axis-aligned edges half a sub-pixel off the sample points, on both sides.
    double x = 1.5;
    for (double o : {h, -h, 3 * h, -3 * h}) {
        c.tris.push_back({at(c, x + o, 1.5 + o), at(c, x + 4 + o, 1.5 + o), at(c, x + o, 5.5 + o)});
        c.tris.push_back({at(c, x + 4 + o, 12.5 + o), at(c, x + o, 12.5 + o), at(c, x + 4 + o, 8.5 + o)});
        x += 7;
    }
    // Left edges B -> A through the sample point (5.5, 18.5) when A.x is 1665 sub-pixels
    // (odd: rounding down puts it there, to even does not) or, 8 px further right,
    // 3714 (even: rounding to even puts it there, away from zero does not).
    c.tris.push_back({at(c, 4.5, 16.5), at(c, 1665.5 * s, 5250 * s), at(c, 9.5, 18.0)});
    c.tris.push_back({at(c, 12.5, 16.5), at(c, 3714.5 * s, 5252 * s), at(c, 17.5, 18.0)});

    // The case tells the three rules apart...
    const Image<int32_t> even = cpu_coverage(with_ties_rounded(c, Tie::even));
    EXPECT_FALSE(differences(even, cpu_coverage(with_ties_rounded(c, Tie::away_from_zero))).empty());
    EXPECT_FALSE(differences(even, cpu_coverage(with_ties_rounded(c, Tie::down))).empty());
    for (bool reversed : {false, true}) {
        SCOPED_TRACE(reversed ? "reversed winding" : "as given");
        const Case k = reversed ? with_reversed_winding(c) : c;
        const Image<int32_t> g = gl().draw(k);
        // ...and llvmpipe is the CPU given the ties already rounded to even.
        const auto model = differences(g, cpu_coverage(with_ties_rounded(k, Tie::even)));
        EXPECT_TRUE(model.empty()) << describe(model, "ties rounded to even");
        expect_known_difference(kFixedSnappingTies, "kFixedSnappingTies", differences(g, cpu_coverage(k)));
    }
}

// Triangles leaving the viewport: llvmpipe clips x and y at +-w in float32 and
// snaps the new vertices, which moves the visible part of the edges slightly.
TEST_F(RasterVsLlvmpipe, KnownDifference_ViewportClippingWithoutGuardBand) {
    {
        // A sliver crossing the bottom and top of a 32 x 32 viewport. The sample
        // (23.5, 17.5) is 0.076 sub-pixel inside the edge between the CPU's snapped
        // vertices (6065, -1438) -> (5926, 15376), and 0.187 sub-pixel outside the
        // edge between llvmpipe's snapped clip points (6053, 0) -> (5985, 8192).
        Case c;
        c.tris.push_back({glm::vec4(0x1.ec248p-2f, -0x1.59e61cp+0f, 0.0f, 1.0f),
                          glm::vec4(0x1.c9628p-2f, 0x1.607d6cp+1f, 0.0f, 1.0f),
                          glm::vec4(0x1.ab288p-2f, 0x1.d7237p-1f, 0.0f, 1.0f)});
        const Image<int32_t> g = gl().draw(c);
        EXPECT_EQ(g.at(23, 17), -1);
        const auto model = differences(g, llvmpipe_front_end_model(c));
        EXPECT_TRUE(model.empty()) << describe(model, "front-end model");
        expect_known_difference(kFixedGuardBand, "kFixedGuardBand", differences(g, cpu_coverage(c)));
    }
    // Random large triangles, most of them crossing the viewport's sides, each
    // drawn on its own; flat (w = 1) and with perspective.
    for (bool perspective : {false, true}) {
        SCOPED_TRACE(perspective ? "perspective" : "w = 1");
        std::mt19937 rng(perspective ? 1234u : 4321u);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f), wd(0.5f, 2.0f);
        std::vector<Diff> cpu_diffs;
        size_t px = 0;
        for (int i = 0; i < 300; ++i) {
            Case c;
            Tri t;
            for (glm::vec4& v : t) {
                const float w = perspective ? wd(rng) : 1.0f;
                v = glm::vec4(4.0f * u(rng) * w, 4.0f * u(rng) * w, 0.5f * u(rng) * w, w);
            }
            c.tris.push_back(t);
            const Image<int32_t> g = gl().draw(c);
            px += covered(g);
            const auto model = differences(g, llvmpipe_front_end_model(c));
            EXPECT_TRUE(model.empty()) << "triangle " << i << ": " << describe(model, "front-end model");
            for (const Diff& d : differences(g, cpu_coverage(c))) cpu_diffs.push_back(d);
        }
        EXPECT_GT(px, 50000u);
        expect_known_difference(kFixedGuardBand, "kFixedGuardBand", cpu_diffs);
    }
}

// Overlapping coplanar triangles at one depth: GL_LESS keeps the first drawn.
TEST_F(RasterVsLlvmpipe, KnownDifference_EqualDepthKeepsDrawOrder) {
    Case c;
    std::mt19937 rng(99u);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 30; ++i) {
        Tri t;
        for (glm::vec4& v : t) v = glm::vec4(u(rng), u(rng), 0.0f, 1.0f);
        c.tris.push_back(t);
    }
    for (bool reversed : {false, true}) {
        SCOPED_TRACE(reversed ? "reversed winding" : "as given");
        // At NDC z = 0.5 (window 0.75, 24-bit value 12582911.25) the CPU matches exactly.
        Case k = reversed ? with_reversed_winding(c) : c;
        for (Tri& t : k.tris)
            for (glm::vec4& v : t) v.z = 0.5f;
        Image<int32_t> g = gl().draw(k);
        auto d = differences(g, draw_order_model(k));
        EXPECT_TRUE(d.empty()) << describe(d, "draw order");
        d = differences(g, cpu_coverage(k));
        EXPECT_TRUE(d.empty()) << describe(d);
        // At NDC z = 0 (window 0.5, 24-bit value 8388607.5, a rounding tie) it does not.
        for (Tri& t : k.tris)
            for (glm::vec4& v : t) v.z = 0.0f;
        g = gl().draw(k);
        d = differences(g, draw_order_model(k));
        EXPECT_TRUE(d.empty()) << describe(d, "draw order");
        expect_known_difference(kFixedEqualDepth, "kFixedEqualDepth", differences(g, cpu_coverage(k)));
    }
}

// Fragments whose 24-bit depth is 0xffffff fail GL_LESS against the cleared 1.0.
TEST_F(RasterVsLlvmpipe, KnownDifference_DepthOneIsNotDrawn) {
    Case c;
    const float one = 1.0f, below = 1.0f - 0x1p-23f, tie = 1.0f - 0x1p-24f;
    // On the far plane (not clipped: z = w): window depth 1.0.
    c.tris.push_back({glm::vec4(-0.9f, -0.9f, one, 1.0f), glm::vec4(-0.1f, -0.9f, one, 1.0f), glm::vec4(-0.5f, -0.1f, one, 1.0f)});
    // Window depth 1 - 2^-24: 24-bit 16777214.00000006, drawn.
    c.tris.push_back({glm::vec4(0.1f, 0.1f, below, 1.0f), glm::vec4(0.9f, 0.1f, below, 1.0f), glm::vec4(0.5f, 0.9f, below, 1.0f)});
    // Window depth 1 - 2^-25 (1.0 in float): 24-bit 16777214.5 rounds to 0xffffff.
    c.tris.push_back({glm::vec4(0.1f, -0.9f, tie, 1.0f), glm::vec4(0.9f, -0.9f, tie, 1.0f), glm::vec4(0.5f, -0.1f, tie, 1.0f)});
    const Image<int32_t> g = gl().draw(c);
    Image<int32_t> model = cpu_coverage(only(c, 1));
    for (int32_t& v : model.pixels)
        if (v >= 0) v = 1;
    EXPECT_GT(covered(model), 50u);
    const auto d = differences(g, model);
    EXPECT_TRUE(d.empty()) << describe(d, "only triangle 1 drawn");
    expect_known_difference(kFixedDepthOne, "kFixedDepthOne", differences(g, cpu_coverage(c)));
}

// ---- random clipped scenes -----------------------------------------------------------

// Large random triangles with perspective, crossing the near and far planes (and,
// in the second kind, the viewport's sides), drawn with depth. Each pixel where
// the CPU differs from llvmpipe must be float-sensitive (a move of one input
// coordinate by <= 4 float ulps gives it to llvmpipe's triangle), or, while the
// known differences are unfixed, be what the front-end model gives (to within
// the same 4 ulps) or what the depth-1.0 rule explains. Float-sensitive pixels
// must stay rare.
TEST_F(RasterVsLlvmpipe, RandomClippedPerspectiveTriangles) {
    for (int kind = 0; kind < 2; ++kind) {
        SCOPED_TRACE(kind == 0 ? "near/far only" : "near/far and x/y");
        size_t px = 0, diffs = 0, sensitive = 0, known = 0;
        for (unsigned scene = 0; scene < 300; ++scene) {
            Case c;
            c.width = c.height = 64;
            std::mt19937 rng(1000u * unsigned(kind) + scene);
            std::uniform_real_distribution<float> u(-1.0f, 1.0f), wd(0.05f, 2.0f);
            const float reach = kind == 0 ? 1.0f : 1.5f;  // |x|, |y| <= w: no x/y clipping
            for (int i = 0; i < 80; ++i) {
                Tri t;
                for (glm::vec4& v : t) {
                    const float w = wd(rng);
                    v = glm::vec4(reach * u(rng) * w, reach * u(rng) * w, 2.0f * u(rng) * w, w);
                }
                c.tris.push_back(t);
            }
            const Image<int32_t> g = gl().draw(c);
            px += covered(g);
            const auto d = differences(g, cpu_coverage(c));
            if (d.empty()) continue;
            const Image<int32_t> model = llvmpipe_front_end_model(c);
            for (const Diff& e : d) {
                ++diffs;
                const bool model_known = !kFixedGuardBand || !kFixedSnappingTies;
                if (model_known && (model.at(e.x, e.y) == e.gl || float_sensitive(c, e, llvmpipe_front_end_model))) {
                    ++known;
                } else if (!kFixedDepthOne && winner_at_depth_one(c, e)) {
                    ++known;
                } else if (float_sensitive(c, e, cpu_coverage)) {
                    ++sensitive;
                } else {
                    ADD_FAILURE() << fmt::format("scene {}: pixel ({}, {}) is {} in llvmpipe, {} in the CPU, unexplained",
                                                 scene, e.x, e.y, e.gl, e.cpu);
                }
            }
        }
        std::printf("[ clipped  ] %s: %zu covered pixels, %zu differ: %zu float-sensitive, %zu known differences\n",
                    kind == 0 ? "near/far only" : "near/far and x/y", px, diffs, sensitive, known);
        EXPECT_GT(px, 800000u);
        EXPECT_LE(sensitive * 100000, px) << "more than 1 in 100000 pixels float-sensitive";
    }
}

}  // namespace
}  // namespace glint
