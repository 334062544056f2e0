// The sanitizer's instrumentation (shader/sanitizer.hpp) as a pure function:
// which calls are wrapped, the site table (operation, stage, bit, the
// student's line), lines unchanged, and glslang accepting what the driver gets.
#include <string>

#include <gtest/gtest.h>

#include "shader/glsl_tokens.hpp"
#include "shader/glslang_validator.hpp"
#include "diagnose/sanitizer_verdict.hpp"
#include "shader/sanitizer.hpp"

namespace glint {
namespace {

const std::string kVert =
    "#version 300 es\n"
    "in vec3 p;\n"
    "uniform float s;\n"
    "out vec3 c;\n"
    "void main() {\n"
    "    c = vec3(pow(p.x, s));\n"  // 6: a vertex site
    "    gl_Position = vec4(p, 1.0);\n"
    "}\n";

std::string frag(const std::string& body) {
    return "#version 300 es\nprecision highp float;\nin vec3 c;\nuniform float s;\nout vec4 o;\nvoid main() {\n" + body +
           "\n}\n";
}

InstrumentedPair instrument(const std::string& fragment_body) {
    ShaderPair pair{{"t.vert", kVert, 0}, {"t.frag", frag(fragment_body), 0}};
    return instrument_for_sanitizer(pair);
}

const SanitizerSite* site(const InstrumentedPair& p, Stage stage, SanitizerOp op) {
    for (const auto& s : p.sites)
        if (s.stage == stage && s.op == op) return &s;
    return nullptr;
}

TEST(SanitizerInstrument, EveryWrappedOperationGetsASiteAndCompiles) {
    struct Case {
        const char* body;
        SanitizerOp op;
    };
    const Case cases[] = {
        {"    o = vec4(vec3(pow(c.x, s)), 1.0);", SanitizerOp::pow_undefined},
        {"    o = vec4(pow(c, vec3(s)), 1.0);", SanitizerOp::pow_undefined},
        {"    o = vec4(normalize(c), 1.0);", SanitizerOp::normalize_zero},
        {"    o = vec4(vec3(inversesqrt(c.y)), 1.0);", SanitizerOp::inversesqrt_domain},
        {"    o = vec4(sqrt(c), 1.0);", SanitizerOp::sqrt_negative},
        {"    o = vec4(vec2(log(c.xy)), 0.0, 1.0);", SanitizerOp::log_domain},
        {"    o = vec4(vec3(log2(c.z)), 1.0);", SanitizerOp::log_domain},
    };
    for (const auto& k : cases) {
        const InstrumentedPair p = instrument(k.body);
        ASSERT_TRUE(p.ok) << k.body << ": " << p.why_not;
        const SanitizerSite* s = site(p, Stage::fragment, k.op);
        ASSERT_TRUE(s) << k.body;
        EXPECT_EQ(s->line, 7) << k.body;
        EXPECT_EQ(s->bit, 0);
        // The vertex stage's pow, and each stage's output check.
        const SanitizerSite* v = site(p, Stage::vertex, SanitizerOp::pow_undefined);
        ASSERT_TRUE(v);
        EXPECT_EQ(v->line, 6);
        EXPECT_TRUE(site(p, Stage::vertex, SanitizerOp::nan_or_inf_output));
        EXPECT_TRUE(site(p, Stage::fragment, SanitizerOp::nan_or_inf_output));
        EXPECT_EQ(count_line_ends(p.pair.vertex.text), count_line_ends(kVert));
        EXPECT_EQ(count_line_ends(p.pair.fragment.text), count_line_ends(frag(k.body)));
        const ValidationResult r = validate_with_glslang(p.pair);
        std::string errors;
        for (const auto& d : r.diagnostics) errors += d.format() + "\n";
        EXPECT_TRUE(r.ok) << k.body << "\n" << errors << p.pair.fragment.text;
    }
}

TEST(SanitizerInstrument, ClampedOrAbsentOperationsAreStillWrappedButOthersAreNot) {
    // Instrumentation is per call, not per value: the flag says whether the run met the domain error.
    const InstrumentedPair p = instrument("    o = vec4(vec3(max(dot(c, c), 0.0)) + fract(c), 1.0);");
    ASSERT_TRUE(p.ok) << p.why_not;
    EXPECT_FALSE(site(p, Stage::fragment, SanitizerOp::pow_undefined));
    EXPECT_FALSE(site(p, Stage::fragment, SanitizerOp::normalize_zero));
    EXPECT_EQ(p.pair.fragment.text.find("glint_max"), std::string::npos);
    // A member called pow is no call of the builtin.
    const InstrumentedPair q = instrument("    o = vec4(c.x, c.y, c.z, 1.0);");
    ASSERT_TRUE(q.ok);
    EXPECT_EQ(q.sites.size(), 3u);  // the vertex pow and the two output checks
}

TEST(SanitizerInstrument, FragmentOutputGetsLocationZeroAndTheFlagsLocationOne) {
    const InstrumentedPair p = instrument("    o = vec4(c, 1.0);");
    ASSERT_TRUE(p.ok);
    EXPECT_NE(p.pair.fragment.text.find("layout(location = 0) out vec4 o;"), std::string::npos);
    EXPECT_NE(p.pair.fragment.text.find("layout(location = 1) out highp uvec4 glint_sanitizer;"), std::string::npos);
    EXPECT_NE(p.pair.fragment.text.find("void glint_main()"), std::string::npos);
    // Two outputs: not instrumented (the sanitizer says why; the check goes on without it).
    ShaderPair two{{"t.vert", kVert, 0},
                   {"t.frag", "#version 300 es\nprecision highp float;\nlayout(location = 0) out vec4 a;\n"
                              "layout(location = 1) out vec4 b;\nvoid main() { a = vec4(1.0); b = a; }\n", 0}};
    const InstrumentedPair q = instrument_for_sanitizer(two);
    EXPECT_FALSE(q.ok);
    EXPECT_FALSE(q.why_not.empty());
}

TEST(SanitizerInstrument, Es100AndDesktopAreNotInstrumented) {
    ShaderPair es100{{"t.vert", "attribute vec3 p;\nvoid main() { gl_Position = vec4(normalize(p), 1.0); }\n", 0},
                     {"t.frag", "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n", 0}};
    const InstrumentedPair p = instrument_for_sanitizer(es100);
    EXPECT_FALSE(p.ok);
    EXPECT_NE(p.why_not.find("GLSL ES 3.00"), std::string::npos);
}

TEST(SanitizerInstrument, SitesPastTheBitsAreLeftAsWritten) {
    std::string body = "    float a = 0.0;\n";
    for (int i = 0; i < 40; ++i) body += "    a += sqrt(c.x + float(" + std::to_string(i) + "));\n";
    body += "    o = vec4(a);";
    const InstrumentedPair p = instrument(body);
    ASSERT_TRUE(p.ok) << p.why_not;
    EXPECT_EQ(p.uninstrumented, size_t(40 - kFragmentSiteBits));
    const ValidationResult r = validate_with_glslang(p.pair);
    EXPECT_TRUE(r.ok);
}

size_t count_sites(const InstrumentedPair& p, SanitizerOp op) {
    size_t n = 0;
    for (const auto& s : p.sites) n += s.op == op;
    return n;
}

void expect_compiles(const InstrumentedPair& p, const std::string& what) {
    ASSERT_TRUE(p.ok) << what << ": " << p.why_not;
    const ValidationResult r = validate_with_glslang(p.pair);
    std::string errors;
    for (const auto& d : r.diagnostics) errors += d.format() + "\n";
    EXPECT_TRUE(r.ok) << what << "\n" << errors << p.pair.fragment.text;
}

TEST(SanitizerInstrument, DivisionsByAVariableAreWrappedAndCompile) {
    struct Case {
        const char* body;
        size_t sites;
    };
    const Case cases[] = {
        {"    o = vec4(c / s, 1.0);", 1},
        {"    o = vec4(c / c.x, 1.0);", 1},
        {"    o = vec4(vec3(1.0) / (c + vec3(s)), 1.0);", 1},
        {"    vec3 d = c; d /= dot(c, c) + s; o = vec4(d, 1.0);", 1},
        {"    o = vec4(c / length(c - vec3(s)) / s, 1.0);", 2},
        {"    o = vec4(vec3(pow(c.x, s / c.y)), 1.0);", 1},            // the divisor's end is pow's `)`
        {"    o = vec4(c / sqrt(s), 1.0);", 1},                       // a wrapped call as the divisor
        {"    int k = int(s); o = vec4(c, float(7 / k));", 1},        // int: a pass-through overload
        {"    float a[2]; a[0] = s; o = vec4(c / a[0], 1.0);", 1},
    };
    for (const auto& k : cases) {
        const InstrumentedPair p = instrument(k.body);
        expect_compiles(p, k.body);
        EXPECT_EQ(count_sites(p, SanitizerOp::division_by_zero), k.sites) << k.body;
        const SanitizerSite* d = site(p, Stage::fragment, SanitizerOp::division_by_zero);
        ASSERT_TRUE(d) << k.body;
        EXPECT_EQ(d->line, 7) << k.body;
        EXPECT_NE(p.pair.fragment.text.find("glint_divisor("), std::string::npos) << k.body;
        EXPECT_EQ(count_line_ends(p.pair.fragment.text), count_line_ends(frag(k.body)));
    }
}

TEST(SanitizerInstrument, LiteralConstantAndUnclearDivisorsAreLeftAlone) {
    const char* bodies[] = {
        "    o = vec4(c / 2.2, 1.0);",
        "    o = vec4(c / (2.0 * 3.0), 1.0);",
        "    o = vec4(c / float(3), 1.0);",
        "    const float k = 1.0; const float g = 1.0 / k; o = vec4(c * g, 1.0);",  // a call is no constant
        "    o = vec4(c / -s, 1.0);",                                                // unary minus: not guessed
        "    vec3 d = c; d /= 2.0; o = vec4(d, 1.0);",
    };
    for (const char* body : bodies) {
        const InstrumentedPair p = instrument(body);
        expect_compiles(p, body);
        EXPECT_EQ(count_sites(p, SanitizerOp::division_by_zero), 0u) << body;
        // The helper definitions are there; no call of them.
        const std::string& t = p.pair.fragment.text;
        EXPECT_EQ(t.find("glint_divisor(", t.find("void glint_main")), std::string::npos) << body;
    }
    EXPECT_EQ(sanitizer_op_name(SanitizerOp::division_by_zero), "division");
    SanitizerFinding f;
    f.operation = "division";
    f.file = "shader.frag";
    f.line = 12;
    f.decided = 40;
    EXPECT_EQ(sanitizer_verdict_text(f),
              "division by zero (shader.frag:12) decides 40 px: undefined in GLSL, so a browser or GPU may show "
              "them otherwise — guard the divisor so that it cannot be 0, e.g. max(d, 1e-4)");
}

TEST(SanitizerInstrument, SitesOfFlagWords) {
    const InstrumentedPair p = instrument("    o = vec4(normalize(c), 1.0);");
    ASSERT_TRUE(p.ok);
    EXPECT_TRUE(sites_of(p, 0u, 0u).empty());
    const auto f = sites_of(p, 1u, 0u);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0]->op, SanitizerOp::normalize_zero);
    const auto v = sites_of(p, 1u << kOutputBitFragment, 1u);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(sanitizer_op_words(SanitizerOp::pow_undefined), "pow(x, y) with x < 0, or x = 0 and y <= 0");
}

}  // namespace
}  // namespace glint
