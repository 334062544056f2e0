// Zero-initialisation as WebGL does it (shader/zero_init.hpp): which variables
// get a zero, where the rewrite puts it (lines unchanged), and which reads
// before writes the analysis is sure of.
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "shader/glsl_tokens.hpp"
#include "shader/zero_init.hpp"

namespace glint {
namespace {

// A copy, never a pointer into `cs`: callers pass the temporary zero_init_candidates() returns.
std::optional<ZeroInitCandidate> find(const std::vector<ZeroInitCandidate>& cs, const std::string& name) {
    for (const auto& c : cs)
        if (c.name == name) return c;
    return std::nullopt;
}

// Issue 24's Gouraud vertex shader: diffuse and specular accumulate from nothing.
const std::string kAccumulating =
    "#version 300 es\n"              // 1
    "in vec3 p;\n"                   // 2
    "uniform float kd;\n"            // 3
    "out vec3 diffuse;\n"            // 4
    "out vec3 specular;\n"           // 5
    "out vec3 written;\n"            // 6
    "void main() {\n"                // 7
    "    written = p;\n"             // 8
    "    diffuse = diffuse + kd * p;\n"  // 9
    "    specular += p;\n"           // 10
    "    gl_Position = vec4(p, 1.0);\n"  // 11
    "}\n";

TEST(ZeroInit, OutputsReadFirstAreFoundWithTheirLine) {
    const auto cs = zero_init_candidates(kAccumulating, Stage::vertex);
    ASSERT_EQ(cs.size(), 3u);
    const auto d = find(cs, "diffuse");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->kind, ZeroInitKind::output);
    EXPECT_TRUE(d->read_before_written);
    EXPECT_EQ(d->read_line, 9);
    const auto s = find(cs, "specular");
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->read_before_written);
    EXPECT_EQ(s->read_line, 10);
    // Written first: a candidate (it gets its zero) but no finding.
    const auto w = find(cs, "written");
    ASSERT_TRUE(w);
    EXPECT_FALSE(w->read_before_written);
    EXPECT_FALSE(w->never_written);
}

TEST(ZeroInit, OutputsAreZeroedAtMainsStartOnTheSameLine) {
    const std::string out = zero_initialise(kAccumulating, Stage::vertex);
    EXPECT_EQ(count_line_ends(out), count_line_ends(kAccumulating));
    EXPECT_NE(out.find("void main() { diffuse = vec3(0); specular = vec3(0); written = vec3(0);\n"), std::string::npos)
        << out;
    // The declarations themselves are untouched: GLSL ES allows no initialiser on an output.
    EXPECT_NE(out.find("out vec3 diffuse;\n"), std::string::npos);
}

TEST(ZeroInit, WarningNamesVariableFileAndStudentLine) {
    ShaderFile f{"gouraud.vert", kAccumulating, 0};
    const auto ws = zero_init_warnings(f, Stage::vertex);
    ASSERT_EQ(ws.size(), 2u);
    EXPECT_EQ(ws[0], "`diffuse` is read before it is written (gouraud.vert:9): browsers start it at 0, other GPUs may "
                     "not — initialise it");
    EXPECT_NE(ws[1].find("`specular` is read before it is written (gouraud.vert:10)"), std::string::npos);
    // A prelude's lines are subtracted.
    f.prelude_lines = 2;
    EXPECT_NE(zero_init_warnings(f, Stage::vertex)[0].find("(gouraud.vert:7)"), std::string::npos);
}

TEST(ZeroInit, LocalsGetAnInitialiserAndAReadFirstIsFound) {
    const std::string src =
        "#version 300 es\nprecision highp float;\nout vec4 c;\n"
        "void main() {\n"
        "    float a;\n"             // 5: read first
        "    vec3 b, d = vec3(1.0);\n"  // 6: b written first, d initialised
        "    highp float e;\n"       // 7: never used
        "    b = vec3(2.0);\n"
        "    a += 1.0;\n"            // 9
        "    c = vec4(a, b.x, d.y, e);\n"
        "}\n";
    const auto cs = zero_init_candidates(src, Stage::fragment);
    const auto a = find(cs, "a");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->kind, ZeroInitKind::local);
    EXPECT_TRUE(a->read_before_written);
    EXPECT_EQ(a->read_line, 9);
    const auto b = find(cs, "b");
    ASSERT_TRUE(b);
    EXPECT_FALSE(b->read_before_written);
    EXPECT_FALSE(find(cs, "d"));  // it has an initialiser
    // e is read (line 10) before anything writes it.
    const auto e = find(cs, "e");
    ASSERT_TRUE(e);
    EXPECT_TRUE(e->read_before_written);
    EXPECT_EQ(e->read_line, 10);
    const std::string out = zero_initialise(src, Stage::fragment);
    EXPECT_EQ(count_line_ends(out), count_line_ends(src));
    EXPECT_NE(out.find("    float a = float(0);\n"), std::string::npos) << out;
    EXPECT_NE(out.find("    vec3 b = vec3(0), d = vec3(1.0);\n"), std::string::npos) << out;
    EXPECT_NE(out.find("    highp float e = float(0);\n"), std::string::npos) << out;
    EXPECT_NE(out.find("void main() { c = vec4(0);\n"), std::string::npos) << out;
}

TEST(ZeroInit, UnsureFlowsAreInitialisedButNotWarnedAbout) {
    const std::string src =
        "#version 300 es\nprecision highp float;\nuniform bool u;\nout vec4 c;\n"
        "void set(out float x) { x = 1.0; }\n"
        "void main() {\n"
        "    float viaOut; set(viaOut);\n"        // an out parameter writes it
        "    float branch; if (u) branch = 1.0; else branch = 2.0;\n"
        "    vec2 part; part.x = 1.0; part.y = 2.0;\n"  // written a part at a time
        "    c = vec4(viaOut, branch, part);\n"
        "}\n";
    const auto cs = zero_init_candidates(src, Stage::fragment);
    for (const char* name : {"viaOut", "branch", "part"}) {
        const auto v = find(cs, name);
        ASSERT_TRUE(v) << name;
        EXPECT_FALSE(v->read_before_written) << name;
    }
    const std::string out = zero_initialise(src, Stage::fragment);
    EXPECT_NE(out.find("float viaOut = float(0);"), std::string::npos);
    EXPECT_NE(out.find("vec2 part = vec2(0);"), std::string::npos);
    // The parameter x is no local.
    EXPECT_EQ(out.find("x = float(0)"), std::string::npos);
}

TEST(ZeroInit, StructMembersBlocksParametersArraysAndUniformsAreLeftAlone) {
    const std::string src =
        "#version 300 es\nprecision highp float;\n"
        "struct L { vec3 p; float i; };\n"
        "uniform U { vec3 q; };\n"
        "uniform vec3 k;\nin vec3 n;\n"
        "float g;\n"  // a global: a constant initialiser is allowed
        "vec3 f(vec3 a, float b);\n"
        "out vec4 c;\n"
        "vec3 f(vec3 a, float b) { struct M { float m; } mm; mm.m = b; return a * mm.m; }\n"
        "void main() { float arr[2]; arr[0] = 1.0; arr[1] = g; L l; l.p = k; c = vec4(f(n + l.p, arr[1]), 1.0); }\n";
    const std::string out = zero_initialise(src, Stage::fragment);
    EXPECT_NE(out.find("struct L { vec3 p; float i; };"), std::string::npos);
    EXPECT_NE(out.find("uniform U { vec3 q; };"), std::string::npos);
    EXPECT_NE(out.find("uniform vec3 k;\nin vec3 n;\n"), std::string::npos);
    EXPECT_NE(out.find("float g = float(0);\n"), std::string::npos) << out;
    EXPECT_NE(out.find("vec3 f(vec3 a, float b);\n"), std::string::npos);
    EXPECT_NE(out.find("struct M { float m; } mm;"), std::string::npos);
    EXPECT_NE(out.find("float arr[2];"), std::string::npos);
    EXPECT_EQ(count_line_ends(out), count_line_ends(src));
    // g is used in main only, and first read there.
    const auto g = find(zero_init_candidates(src, Stage::fragment), "g");
    ASSERT_TRUE(g);
    EXPECT_EQ(g->kind, ZeroInitKind::global);
    EXPECT_TRUE(g->read_before_written);
}

TEST(ZeroInit, Es100VaryingIsAVertexOutputOnly) {
    const std::string vs = "attribute vec3 p;\nvarying vec3 v;\nvoid main() { v += p; gl_Position = vec4(p, 1.0); }\n";
    const auto v = find(zero_init_candidates(vs, Stage::vertex), "v");
    ASSERT_TRUE(v);
    EXPECT_EQ(v->kind, ZeroInitKind::output);
    EXPECT_TRUE(v->read_before_written);
    EXPECT_NE(zero_initialise(vs, Stage::vertex).find("void main() { v = vec3(0); v += p;"), std::string::npos);
    const std::string fs = "precision mediump float;\nvarying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n";
    EXPECT_TRUE(zero_init_candidates(fs, Stage::fragment).empty());
    EXPECT_EQ(zero_initialise(fs, Stage::fragment), fs);
}

TEST(ZeroInit, OutputNeverWrittenAndHelperFunctionsAndMacros) {
    const std::string never = "#version 300 es\nout vec3 unused;\nvoid main() { gl_Position = vec4(0.0); }\n";
    const auto u = find(zero_init_candidates(never, Stage::vertex), "unused");
    ASSERT_TRUE(u);
    EXPECT_TRUE(u->never_written);
    EXPECT_NE(zero_init_warnings({"a.vert", never, 0}, Stage::vertex)[0].find("`unused` is never written (a.vert:2)"),
              std::string::npos);
    // Written in a helper main calls: the order of calls decides; no finding.
    const std::string helper =
        "#version 300 es\nout vec3 o;\nvoid w() { o = vec3(1.0); }\nvoid main() { w(); o = o * 2.0; }\n";
    EXPECT_FALSE(find(zero_init_candidates(helper, Stage::vertex), "o")->read_before_written);
    // A macro mentions it: no finding.
    const std::string macro = "#version 300 es\n#define SET o = vec3(1.0)\nout vec3 o;\nvoid main() { SET; o += o; }\n";
    const auto m = find(zero_init_candidates(macro, Stage::vertex), "o");
    ASSERT_TRUE(m);
    EXPECT_FALSE(m->read_before_written);
    EXPECT_FALSE(m->never_written);
}

TEST(ZeroInit, WrittenFirstGivesNoWarning) {
    const std::string src =
        "#version 300 es\nin vec3 p;\nout vec3 diffuse;\n"
        "void main() {\n    vec3 acc;\n    acc = p;\n    diffuse = vec3(0.0);\n    diffuse = diffuse + acc;\n"
        "    gl_Position = vec4(p, 1.0);\n}\n";
    EXPECT_TRUE(zero_init_warnings({"w.vert", src, 0}, Stage::vertex).empty());
}

TEST(ZeroInit, ModeNames) {
    EXPECT_EQ(parse_zero_init_mode("browser"), ZeroInitMode::browser);
    EXPECT_EQ(parse_zero_init_mode("as-written"), ZeroInitMode::as_written);
    EXPECT_FALSE(parse_zero_init_mode("zero"));
    EXPECT_EQ(zero_init_mode_name(ZeroInitMode::as_written), "as-written");
}

}  // namespace
}  // namespace glint
