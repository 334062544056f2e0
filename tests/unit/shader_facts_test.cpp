// Shader facts from glslang's AST (shader/shader_facts.cpp): a varying the
// vertex shader never writes, and which uniforms the fragment colour depends
// on. Every way a student writes a varying without a plain `v = ...` must
// count as a write: a fact becomes the diagnosis, so a false one is a wrong
// diagnosis of a failing shader.
#include <string>

#include <gtest/gtest.h>

#include "shader/glslang_validator.hpp"

namespace glint {
namespace {

ShaderFacts facts_of(const std::string& vert, const std::string& frag) {
    const ValidationResult r = validate_with_glslang({{"shader.vert", vert}, {"shader.frag", frag}});
    EXPECT_TRUE(r.ok) << (r.diagnostics.empty() ? "" : r.diagnostics.front().format());
    return r.facts;
}

const std::string kFrag = R"(#version 300 es
precision highp float;
in vec3 vNormal;
uniform vec3 lightDirection;
out vec4 fragColor;
void main() {
    float d = max(dot(normalize(vNormal), normalize(lightDirection)), 0.0);
    fragColor = vec4(vec3(d), 1.0);
}
)";

std::string vert_with(const std::string& declarations, const std::string& body) {
    return "#version 300 es\nin vec3 aPosition;\nin vec3 aNormal;\nuniform mat4 mvp;\n" + declarations +
           "\nvoid main() {\n    gl_Position = mvp * vec4(aPosition, 1.0);\n" + body + "\n}\n";
}

bool unwritten(const ShaderFacts& f, const std::string& name) {
    for (const auto& u : f.unwritten_varyings)
        if (u.name == name) return true;
    return false;
}

TEST(ShaderFacts, NeverWrittenVaryingIsNamedWithItsLine) {
    const ShaderFacts f = facts_of(vert_with("out vec3 vNormal;", ""), kFrag);
    ASSERT_TRUE(f.analysed);
    ASSERT_EQ(f.unwritten_varyings.size(), 1u);
    EXPECT_EQ(f.unwritten_varyings[0].name, "vNormal");
    EXPECT_EQ(f.unwritten_varyings[0].line, 5);
}

TEST(ShaderFacts, ReadButNotWrittenInTheVertexShaderIsStillUnwritten) {
    const ShaderFacts f = facts_of(vert_with("out vec3 vNormal;", "    gl_Position.x += vNormal.x;"), kFrag);
    EXPECT_TRUE(unwritten(f, "vNormal"));
}

TEST(ShaderFacts, EveryFormOfWriteCounts) {
    const char* forms[] = {
        "    vNormal = aNormal;",
        "    vNormal.xyz = aNormal;",
        "    vNormal.x = aNormal.x;",
        "    vNormal += aNormal;",
        "    vNormal[1] = 1.0;",
    };
    for (const char* body : forms) {
        const ShaderFacts f = facts_of(vert_with("out vec3 vNormal;", body), kFrag);
        EXPECT_TRUE(f.analysed) << body;
        EXPECT_TRUE(f.unwritten_varyings.empty()) << body;
    }
}

TEST(ShaderFacts, WritesThroughFunctionsCount) {
    const std::string out_param = "out vec3 vNormal;\nvoid setN(out vec3 n) { n = aNormal; }";
    EXPECT_TRUE(facts_of(vert_with(out_param, "    setN(vNormal);"), kFrag).unwritten_varyings.empty());
    const std::string inout_param = "out vec3 vNormal;\nvoid addN(inout vec3 n) { n += aNormal; }";
    EXPECT_TRUE(facts_of(vert_with(inout_param, "    addN(vNormal);"), kFrag).unwritten_varyings.empty());
    const std::string global_in_callee = "out vec3 vNormal;\nvoid pass() { vNormal = aNormal; }";
    EXPECT_TRUE(facts_of(vert_with(global_in_callee, "    pass();"), kFrag).unwritten_varyings.empty());
    const std::string builtin_out = "out vec3 vNormal;";
    EXPECT_TRUE(facts_of(vert_with(builtin_out, "    vec3 w = modf(aNormal, vNormal);"), kFrag).unwritten_varyings.empty());
}

TEST(ShaderFacts, MacrosStructsAndArraysCount) {
    const std::string define = "#define N vNormal\nout vec3 vNormal;";
    EXPECT_TRUE(facts_of(vert_with(define, "    N = aNormal;"), kFrag).unwritten_varyings.empty());

    const std::string frag_array = R"(#version 300 es
precision highp float;
in vec3 vN[2];
out vec4 fragColor;
void main() { fragColor = vec4(vN[0] + vN[1], 1.0); }
)";
    EXPECT_TRUE(facts_of(vert_with("out vec3 vN[2];", "    vN[0] = aNormal; vN[1] = aNormal;"), frag_array)
                    .unwritten_varyings.empty());
    EXPECT_TRUE(unwritten(facts_of(vert_with("out vec3 vN[2];", ""), frag_array), "vN"));

    const std::string frag_struct = R"(#version 300 es
precision highp float;
struct S { vec3 n; };
in S vS;
out vec4 fragColor;
void main() { fragColor = vec4(vS.n, 1.0); }
)";
    EXPECT_TRUE(facts_of(vert_with("struct S { vec3 n; };\nout S vS;", "    vS.n = aNormal;"), frag_struct)
                    .unwritten_varyings.empty());
}

TEST(ShaderFacts, ALocalThatShadowsTheVaryingWritesNoVarying) {
    // The student's slip: a declaration in main() instead of an assignment.
    const ShaderFacts f = facts_of(vert_with("out vec3 vNormal;", "    vec3 vNormal = aNormal;"), kFrag);
    EXPECT_TRUE(unwritten(f, "vNormal"));
    // A parameter of the same name is not the varying either, but the call writes the varying.
    const std::string param = "out vec3 vNormal;\nvoid set(out vec3 vNormal) { vNormal = aNormal; }";
    EXPECT_TRUE(facts_of(vert_with(param, "    set(vNormal);"), kFrag).unwritten_varyings.empty());
}

TEST(ShaderFacts, AVaryingThatNeverReachesTheOutputIsNoFact) {
    const std::string frag = R"(#version 300 es
precision highp float;
in vec3 vNormal;
out vec4 fragColor;
void main() { vec3 unused = normalize(vNormal); fragColor = vec4(1.0); }
)";
    const ShaderFacts f = facts_of(vert_with("out vec3 vNormal;", ""), frag);
    ASSERT_TRUE(f.analysed);
    EXPECT_TRUE(f.unwritten_varyings.empty());
}

TEST(ShaderFacts, AVaryingTheFragmentShaderDoesNotReadIsNoFact) {
    // Declared in both stages but read only by a function main() never calls.
    const std::string frag = R"(#version 300 es
precision highp float;
in vec3 vNormal;
out vec4 fragColor;
vec3 unused() { return vNormal; }
void main() { fragColor = vec4(1.0); }
)";
    EXPECT_TRUE(facts_of(vert_with("out vec3 vNormal;", ""), frag).unwritten_varyings.empty());
}

TEST(ShaderFacts, Glsl100VaryingsToo) {
    const std::string vert = "attribute vec3 aPosition;\nvarying vec3 vNormal;\nvoid main() { gl_Position = vec4(aPosition, 1.0); }\n";
    const std::string frag = "precision mediump float;\nvarying vec3 vNormal;\nvoid main() { gl_FragColor = vec4(vNormal, 1.0); }\n";
    const ShaderFacts f = facts_of(vert, frag);
    ASSERT_EQ(f.unwritten_varyings.size(), 1u);
    EXPECT_EQ(f.unwritten_varyings[0].line, 2);
    EXPECT_TRUE(f.output_written);
}

TEST(ShaderFacts, OutputDependsOnTheLightThroughLocalsAndCalls) {
    const ShaderFacts direct = facts_of(vert_with("out vec3 vNormal;", "    vNormal = aNormal;"), kFrag);
    EXPECT_TRUE(direct.output_depends_on("lightDirection"));
    EXPECT_TRUE(direct.output_written);

    const std::string via_call = R"(#version 300 es
precision highp float;
in vec3 vNormal;
uniform vec3 lightDirection;
out vec4 fragColor;
float lambert(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }
void main() { fragColor = vec4(vec3(lambert(normalize(vNormal), lightDirection)), 1.0); }
)";
    EXPECT_TRUE(facts_of(vert_with("out vec3 vNormal;", "    vNormal = aNormal;"), via_call)
                    .output_depends_on("lightDirection"));
}

TEST(ShaderFacts, ControlDependenceCounts) {
    // The light decides only which branch runs, or whether the pixel is discarded.
    const std::string branch = R"(#version 300 es
precision highp float;
in vec3 vNormal;
uniform vec3 lightDirection;
out vec4 fragColor;
void main() {
    if (dot(vNormal, lightDirection) < 0.0) { fragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
    fragColor = vec4(1.0);
}
)";
    const std::string kill = R"(#version 300 es
precision highp float;
in vec3 vNormal;
uniform vec3 lightDirection;
out vec4 fragColor;
void check() { if (dot(vNormal, lightDirection) < 0.0) discard; }
void main() { check(); fragColor = vec4(1.0); }
)";
    const std::string vert = vert_with("out vec3 vNormal;", "    vNormal = aNormal;");
    EXPECT_TRUE(facts_of(vert, branch).output_depends_on("lightDirection"));
    EXPECT_TRUE(facts_of(vert, kill).output_depends_on("lightDirection"));
}

TEST(ShaderFacts, GouraudColourVaryingCarriesTheVertexUniforms) {
    const std::string vert = vert_with("uniform vec3 lightPosition;\nout vec3 vColor;",
                                       "    vColor = vec3(max(dot(aNormal, normalize(lightPosition - aPosition)), 0.0));");
    const std::string frag = "#version 300 es\nprecision highp float;\nin vec3 vColor;\nout vec4 fragColor;\n"
                             "void main() { fragColor = vec4(vColor, 1.0); }\n";
    const ShaderFacts f = facts_of(vert, frag);
    EXPECT_TRUE(f.output_depends_on("lightPosition"));
    EXPECT_FALSE(f.output_depends_on("mvp"));  // only gl_Position reads it
}

TEST(ShaderFacts, AnOutputThatIgnoresTheLightSaysSo) {
    const std::string frag = R"(#version 300 es
precision highp float;
in vec3 vNormal;
uniform vec3 lightPosition;
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    vec3 l = normalize(lightPosition);   // computed, never used
    float d = max(dot(normalize(vNormal), vec3(0.0, 0.0, 1.0)), 0.0);
    fragColor = vec4(objectColor * d, 1.0);
}
)";
    const ShaderFacts f = facts_of(vert_with("out vec3 vNormal;", "    vNormal = aNormal;"), frag);
    ASSERT_TRUE(f.analysed);
    EXPECT_FALSE(f.output_depends_on("lightPosition"));
    EXPECT_TRUE(f.output_depends_on("objectColor"));
    EXPECT_EQ(f.declared_uniforms, (std::vector<std::string>{"lightPosition", "mvp", "objectColor"}));
}

TEST(ShaderFacts, InterfaceBlocksGiveNoFacts) {
    const std::string frag = R"(#version 300 es
precision highp float;
uniform Light { vec3 lightDirection; };
in vec3 vNormal;
out vec4 fragColor;
void main() { fragColor = vec4(vec3(dot(vNormal, lightDirection)), 1.0); }
)";
    const ShaderFacts f = facts_of(vert_with("out vec3 vNormal;", ""), frag);
    EXPECT_FALSE(f.analysed);
    EXPECT_TRUE(f.unwritten_varyings.empty());
}

}  // namespace
}  // namespace glint
