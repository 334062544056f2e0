// The sanitizer's instrumented render on llvmpipe: each wrapped operation's
// flag is set at the pixels whose fragment (or whose triangle's vertices) met
// the domain error, and at no pixel when the arguments stay inside it.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gl/egl_context.hpp"
#include "gl/gl_program.hpp"
#include "gl/gl_renderer.hpp"
#include "mesh/procedural.hpp"
#include "shader/sanitizer.hpp"

namespace glint {
namespace {

const std::string kVert =
    "#version 300 es\n"
    "in vec3 vertexPosition;\n"
    "uniform vec4 w;\n"
    "out vec3 c;\n"
    "void main() {\n"
    "    c = vertexPosition;\n"
    "    float k = pow(w.x, w.y) > 100.0 ? 2.0 : 1.0;\n"  // 7: a vertex site, undefined when w.x < 0
    "    gl_Position = vec4(vertexPosition * 0.5 * k, 1.0);\n"
    "}\n";

std::string frag(const std::string& expression) {
    return "#version 300 es\nprecision highp float;\nin vec3 c;\nuniform vec4 u;\nout vec4 o;\n"
           "void main() {\n    o = " + expression + ";\n}\n";
}

struct Counts {
    size_t drawn = 0, fragment_flagged = 0, vertex_flagged = 0, output_flagged = 0;
};

Counts render(const std::string& expression, glm::dvec4 u, glm::dvec4 w = {1.0, 2.0, 0.0, 0.0}) {
    ShaderPair pair{{"t.vert", kVert, 0}, {"t.frag", frag(expression), 0}};
    const InstrumentedPair p = instrument_for_sanitizer(pair);
    EXPECT_TRUE(p.ok) << p.why_not;
    GlContext::acquire(GlApi::gles3);
    GlProgram program(p.pair);
    EXPECT_TRUE(program.ok()) << p.pair.fragment.text;
    if (!program.ok()) return {};
    static GlRenderer renderer;
    Binding binding;
    binding.attributes = {{"vertexPosition", GlslType::vec3, AttributeSemantic::position}};
    const std::vector<UniformValue> uniforms = {{"u", Value{GlslType::vec4, {u.x, u.y, u.z, u.w}}},
                                                {"w", Value{GlslType::vec4, {w.x, w.y, w.z, w.w}}}};
    const auto mesh = std::make_shared<const Mesh>(make_sphere(16, 8));
    const GlRenderer::Output shown = renderer.render(program, binding, uniforms, mesh, 64, 64);
    const GlRenderer::SanitizerFlags f = renderer.render_sanitizer(program, binding, uniforms, mesh, 64, 64);
    Counts r;
    for (size_t i = 0; i < f.fragment.size(); ++i) {
        if (shown.drawn.pixels[i]) ++r.drawn;
        if (f.fragment.pixels[i] & 1u) ++r.fragment_flagged;
        if (f.fragment.pixels[i] & (1u << kOutputBitFragment)) ++r.output_flagged;
        if (f.vertex.pixels[i] & 1u) ++r.vertex_flagged;
    }
    return r;
}

struct OpCase {
    const char* expression;
    glm::dvec4 inside, outside;
};

TEST(SanitizerGl, EachOperationFlagsOutsideItsDomainOnly) {
    const OpCase cases[] = {
        {"vec4(vec3(pow(u.x, u.y)) * 0.1, 1.0)", {0.5, 2.0, 0, 0}, {-0.5, 2.0, 0, 0}},
        {"vec4(vec3(pow(u.x, u.y)) * 0.1, 1.0)", {0.5, 0.0, 0, 0}, {0.0, 0.0, 0, 0}},       // pow(0, 0)
        {"vec4(pow(u.xyz, vec3(2.0)) * 0.1, 1.0)", {0.5, 0.5, 0.5, 0}, {0.5, -0.5, 0.5, 0}},  // a vector's component
        {"vec4(normalize(u.xyz) * 0.5 + 0.5, 1.0)", {0.0, 1.0, 0.0, 0}, {0.0, 0.0, 0.0, 0}},
        {"vec4(vec3(inversesqrt(u.x)) * 0.1, 1.0)", {4.0, 0, 0, 0}, {0.0, 0, 0, 0}},
        {"vec4(vec3(sqrt(u.x)) * 0.1, 1.0)", {4.0, 0, 0, 0}, {-1.0, 0, 0, 0}},
        {"vec4(vec3(log(u.x)) * 0.1, 1.0)", {2.0, 0, 0, 0}, {0.0, 0, 0, 0}},
        {"vec4(vec3(log2(u.x)) * 0.1, 1.0)", {2.0, 0, 0, 0}, {-2.0, 0, 0, 0}},
        {"vec4(c / u.x * 0.5 + 0.5, 1.0)", {2.0, 0, 0, 0}, {0.0, 0, 0, 0}},        // division by a uniform
        {"vec4(c / u.xyz * 0.5 + 0.5, 1.0)", {2.0, 1.0, 3.0, 0}, {2.0, 0.0, 3.0, 0}},  // a vector's component
    };
    for (const auto& k : cases) {
        const Counts in = render(k.expression, k.inside);
        ASSERT_GT(in.drawn, 500u) << k.expression;
        EXPECT_EQ(in.fragment_flagged, 0u) << k.expression;
        const Counts out = render(k.expression, k.outside);
        EXPECT_EQ(out.fragment_flagged, out.drawn) << k.expression;
        EXPECT_EQ(out.vertex_flagged, 0u) << k.expression;
    }
}

TEST(SanitizerGl, DivisionByAVaryingZeroOnPartOfTheImageFlagsThatPart) {
    // max(c.x, 0.0) is 0 on the sphere's left half (c.x <= 0) and positive on the right.
    const Counts part = render("vec4(vec3(0.05 / max(c.x, 0.0)), 1.0)", {0, 0, 0, 0});
    ASSERT_GT(part.drawn, 500u);
    EXPECT_GT(part.fragment_flagged, part.drawn / 3);
    EXPECT_LT(part.fragment_flagged, part.drawn * 2 / 3);
    // The same divided by a positive uniform: nowhere.
    const Counts none = render("vec4(vec3(0.05 / max(u.x, 0.0)), 1.0)", {0.5, 0, 0, 0});
    ASSERT_GT(none.drawn, 500u);
    EXPECT_EQ(none.fragment_flagged, 0u);
    EXPECT_EQ(none.output_flagged, 0u);
}

// The two resolutions of a division by zero (shader/sanitizer.hpp): the
// quotient as a huge number with the dividend's sign (glint_resolve 1), or
// about 0 (glint_resolve 2); a nonzero divisor is left as it is.
TEST(SanitizerGl, DivisionResolvesToHugeWithTheDividendsSignOrToZero) {
    ShaderPair pair{{"t.vert", kVert, 0}, {"t.frag", frag("vec4(u.x / u.y, u.z / u.y, u.x / u.w, 1.0)"), 0}};
    const InstrumentedPair p = instrument_for_sanitizer(pair);
    ASSERT_TRUE(p.ok) << p.why_not;
    GlContext::acquire(GlApi::gles3);
    GlProgram program(p.pair);
    ASSERT_TRUE(program.ok()) << p.pair.fragment.text;
    GlRenderer renderer;
    Binding binding;
    binding.attributes = {{"vertexPosition", GlslType::vec3, AttributeSemantic::position}};
    const auto mesh = std::make_shared<const Mesh>(make_sphere(16, 8));
    auto first_drawn = [&](int resolve) {
        const std::vector<UniformValue> uniforms = {{"u", Value{GlslType::vec4, {0.5, 0.0, -0.25, 2.0}}},
                                                    {"w", Value{GlslType::vec4, {1.0, 2.0, 0.0, 0.0}}},
                                                    {"glint_resolve", Value{GlslType::int_, {double(resolve)}}}};
        const GlRenderer::Output o = renderer.render(program, binding, uniforms, mesh, 32, 32);
        for (size_t i = 0; i < o.drawn.size(); ++i)
            if (o.drawn.pixels[i]) return o.raw.pixels[i];
        return glm::vec4(-7.0f);
    };
    const glm::vec4 huge = first_drawn(1), zero = first_drawn(2);
    EXPECT_GT(huge.x, 1e20f);   //  0.5 / 0
    EXPECT_LT(huge.y, -1e20f);  // -0.25 / 0
    EXPECT_FLOAT_EQ(huge.z, 0.25f);
    EXPECT_NEAR(zero.x, 0.0f, 1e-20f);
    EXPECT_NEAR(zero.y, 0.0f, 1e-20f);
    EXPECT_FLOAT_EQ(zero.z, 0.25f);
}

TEST(SanitizerGl, VertexSitesReachTheirTrianglesFragments) {
    const Counts in = render("vec4(c * 0.5 + 0.5, 1.0)", {0, 0, 0, 0}, {1.0, 2.0, 0, 0});
    ASSERT_GT(in.drawn, 500u);
    EXPECT_EQ(in.vertex_flagged, 0u);
    // pow(-1, 2) is undefined (whatever it gives, k is 1 or 2: the sphere is still drawn).
    const Counts out = render("vec4(c * 0.5 + 0.5, 1.0)", {0, 0, 0, 0}, {-1.0, 2.0, 0, 0});
    EXPECT_GT(out.vertex_flagged, 0u);
    EXPECT_EQ(out.fragment_flagged, 0u);
}

TEST(SanitizerGl, NanReachingTheOutputIsFlagged) {
    const Counts in = render("vec4(vec3(u.x / u.y), 1.0)", {1.0, 2.0, 0, 0});
    ASSERT_GT(in.drawn, 500u);
    EXPECT_EQ(in.output_flagged, 0u);
    const Counts out = render("vec4(vec3(u.x / u.y), 1.0)", {0.0, 0.0, 0, 0});  // 0/0
    EXPECT_EQ(out.output_flagged, out.drawn);
}

}  // namespace
}  // namespace glint
