// The repair search's edits of space (harness/repair/repair_candidates.cpp,
// the change_space block, and the inverse-transpose of an `inverse(...)`):
// what each generator makes on a small pair, and what it must not make.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "repair/repair_candidates.hpp"
#include "shader/glsl_tokens.hpp"

namespace glint {
namespace {

const std::string kFrag = "#version 300 es\nprecision highp float;\nin vec3 vp;\nin vec3 vn;\nout vec4 c;\n"
                          "void main() { c = vec4(normalize(vn) + vp, 1.0); }\n";
const std::string kUniforms = "uniform mat4 mMatrix;\nuniform mat4 vMatrix;\nuniform mat4 pMatrix;\n";

// The texts of `stage` that every candidate of `kind` makes; every line stays on its number.
std::vector<std::string> made(const ShaderPair& p, RepairEdit kind, Stage stage) {
    std::vector<std::string> out;
    for (const CandidateEdit& e : repair_candidates(p, {})) {
        if (e.kind != kind) continue;
        const ShaderPair edited = apply_edits(p, {&e});
        EXPECT_EQ(count_line_ends(edited.fragment.text), count_line_ends(p.fragment.text));
        EXPECT_EQ(count_line_ends(edited.vertex.text), count_line_ends(p.vertex.text));
        if (e.stage == stage) out.push_back(edited[stage].text);
    }
    return out;
}

bool any_has(const std::vector<std::string>& texts, const std::string& part) {
    return std::any_of(texts.begin(), texts.end(),
                       [&](const std::string& t) { return t.find(part) != std::string::npos; });
}

ShaderPair vertex_pair(const std::string& body) {
    const std::string v = "#version 300 es\nin vec3 vertexPosition;\nin vec3 vertexNormal;\n" + kUniforms +
                          "out vec3 vp;\nout vec3 vn;\nvoid main() {\n" + body + "}\n";
    return {{"s.vert", v, 0}, {"s.frag", kFrag, 0}};
}

TEST(RepairSpaceEdits, ObjectSpaceNormalGetsTheNormalMatrix) {
    const auto out = made(vertex_pair("    vec4 w = mMatrix * vec4(vertexPosition, 1.0);\n    vp = w.xyz;\n"
                                      "    vn = vertexNormal;\n    gl_Position = pMatrix * vMatrix * w;\n"),
                          RepairEdit::change_space, Stage::vertex);
    EXPECT_TRUE(any_has(out, "vn = transpose(inverse(mat3(mMatrix))) * vertexNormal;"));
    // Never by the projection, and never a second matrix on a normal already transformed.
    EXPECT_FALSE(any_has(out, "mat3(pMatrix)"));
    const auto done = made(vertex_pair("    vp = (mMatrix * vec4(vertexPosition, 1.0)).xyz;\n"
                                       "    vn = transpose(inverse(mat3(mMatrix))) * vertexNormal;\n"
                                       "    gl_Position = pMatrix * vMatrix * vec4(vp, 1.0);\n"),
                           RepairEdit::change_space, Stage::vertex);
    EXPECT_FALSE(any_has(done, "* transpose(inverse(mat3(mMatrix))) * vertexNormal"));
    EXPECT_FALSE(any_has(done, "vn = transpose(inverse(mat3(mMatrix))) * transpose"));
}

TEST(RepairSpaceEdits, ACofactorMatrixLocalBecomesTheInverseTranspose) {
    const auto out = made(vertex_pair("    mat3 m = mat3(mMatrix);\n"
                                      "    mat3 cof = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));\n"
                                      "    vn = cof * vertexNormal;\n    vp = vertexPosition;\n"
                                      "    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);\n"),
                          RepairEdit::change_space, Stage::vertex);
    EXPECT_TRUE(any_has(out, "vn = transpose(inverse(mat3(mMatrix))) * vertexNormal;"));
}

TEST(RepairSpaceEdits, ObjectSpacePositionTakesTheWorldLocalOrTheModelMatrix) {
    const auto out =
        made(vertex_pair("    vec4 world = mMatrix * vec4(vertexPosition, 1.0);\n    vp = vertexPosition;\n"
                         "    vn = vertexNormal;\n    gl_Position = pMatrix * vMatrix * world;\n"),
             RepairEdit::change_space, Stage::vertex);
    EXPECT_TRUE(any_has(out, "vp = world.xyz;"));
    EXPECT_TRUE(any_has(out, "vp = (mMatrix * vec4(vertexPosition, 1.0)).xyz;"));
    // The read inside vec4(...) is already on its way to world space.
    EXPECT_FALSE(any_has(out, "vec4((mMatrix"));
    EXPECT_FALSE(any_has(out, "vec4(world.xyz"));
}

TEST(RepairSpaceEdits, ProjectedPositionLosesItsLeadingFactors) {
    const auto out = made(vertex_pair("    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);\n"
                                      "    vp = gl_Position.xyz / gl_Position.w;\n    vn = vertexNormal;\n"),
                          RepairEdit::change_space, Stage::vertex);
    EXPECT_TRUE(any_has(out, "vp = (mMatrix * vec4(vertexPosition, 1.0)).xyz;"));
    EXPECT_TRUE(any_has(out, "vp = (vMatrix * mMatrix * vec4(vertexPosition, 1.0)).xyz;"));
    EXPECT_TRUE(any_has(out, "vp = vertexPosition;"));
    // The assignment of gl_Position itself is not touched.
    for (const auto& t : out) EXPECT_NE(t.find("gl_Position = pMatrix * vMatrix * mMatrix"), std::string::npos);
}

// `world`: the vertex stage passes a world-space position; else a view-space one.
ShaderPair fragment_pair(const std::string& uniforms, const std::string& body, bool world = true) {
    const std::string v = "#version 300 es\nin vec3 vertexPosition;\n" + kUniforms + "out vec3 p;\nvoid main() {\n" +
                          (world ? "    p = (mMatrix * vec4(vertexPosition, 1.0)).xyz;\n"
                                 : "    p = (vMatrix * mMatrix * vec4(vertexPosition, 1.0)).xyz;\n") +
                          "    gl_Position = pMatrix * vec4(p, 1.0);\n}\n";
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 p;\n" + uniforms + "out vec4 c;\nvoid main() {\n" +
                          body + "}\n";
    return {{"s.vert", v, 0}, {"s.frag", f, 0}};
}

const std::string kLight =
    "uniform vec3 lightPosition;\nuniform vec3 lightDirection;\nuniform bool directionalLight;\n";

TEST(RepairSpaceEdits, LightMovedToViewSpaceAsOneEditWithTheDeclarationItLacks) {
    const std::string body = "    vec3 l = directionalLight ? normalize(lightDirection)\n"
                             "                              : normalize(lightPosition - p);\n"
                             "    c = vec4(l, 1.0);\n";
    // A pair lit in world space is not offered the move (its renders would be wasted).
    EXPECT_FALSE(any_has(made(fragment_pair(kLight, body), RepairEdit::change_space, Stage::fragment), "vMatrix"));
    const ShaderPair p = fragment_pair(kLight, body, false);
    const auto out = made(p, RepairEdit::change_space, Stage::fragment);
    // Both reads in one edit, and vMatrix (declared only by the vertex stage) declared on the first uniform's line.
    EXPECT_TRUE(any_has(out, "uniform vec3 lightPosition; uniform mat4 vMatrix;\n"));
    EXPECT_TRUE(any_has(out,
                        "normalize(mat3(vMatrix) * lightDirection)\n"
                        "                              : normalize((vMatrix * vec4(lightPosition, 1.0)).xyz - p);"));
    // The fix shows both lines it changes, the transform first.
    for (const CandidateEdit& e : repair_candidates(p, {})) {
        if (e.kind != RepairEdit::change_space || e.ops.size() != 3) continue;
        const auto places = places_of(e, p, apply_edits(p, {&e}));
        ASSERT_EQ(places.size(), 3u);
        EXPECT_EQ(places[0].line, 9);
        EXPECT_EQ(places[1].line, 10);
        EXPECT_EQ(places[2].line, 4);
        return;
    }
    FAIL() << "no edit moving both light reads";
}

TEST(RepairSpaceEdits, LightOnlyInViewSpaceMovesBack) {
    const ShaderPair p =
        fragment_pair(kLight + "uniform mat4 vMatrix;\n", "    vec3 lp = (vMatrix * vec4(lightPosition, 1.0)).xyz;\n"
                                                          "    vec3 ld = mat3(vMatrix) * lightDirection;\n"
                                                          "    c = vec4(directionalLight ? ld : lp - p, 1.0);\n");
    const auto out = made(p, RepairEdit::change_space, Stage::fragment);
    EXPECT_TRUE(any_has(out, "vec3 lp = lightPosition;\n    vec3 ld = lightDirection;\n"));
    EXPECT_TRUE(any_has(out, "vec3 lp = lightPosition;\n    vec3 ld = mat3(vMatrix) * lightDirection;\n"));
    // Already in view space: no second view matrix on it.
    EXPECT_FALSE(any_has(out, "vMatrix * vec4((vMatrix"));
}

TEST(RepairSpaceEdits, PointsAndDirections) {
    const std::string u = kLight + "uniform vec3 cameraPosition;\n";
    // A position used as a direction: the surface position is subtracted.
    auto out =
        made(fragment_pair(u, "    vec3 v = normalize(cameraPosition - p);\n"
                              "    c = vec4(directionalLight ? lightDirection : normalize(lightPosition), 1.0);\n"),
             RepairEdit::change_space, Stage::fragment);
    EXPECT_TRUE(any_has(out, "normalize(lightPosition - p)"));
    // A direction used as a point, through a local or inline.
    out = made(fragment_pair(u, "    vec3 lp = directionalLight ? lightDirection : lightPosition;\n"
                                "    c = vec4(normalize(lp - p), 1.0);\n"),
               RepairEdit::change_space, Stage::fragment);
    EXPECT_TRUE(any_has(out, "normalize(directionalLight ? lightDirection : lp - p)"));
    out = made(fragment_pair(
                   u, "    vec3 l = (directionalLight ? lightDirection : lightPosition) - p;\n    c = vec4(l, 1.0);\n"),
               RepairEdit::change_space, Stage::fragment);
    EXPECT_TRUE(any_has(out, "vec3 l = (directionalLight ? lightDirection : lightPosition - p);"));
    // The camera at the origin, the camera from the view matrix, and back to view space.
    const std::string cameras = "    vec3 a = normalize(-p);\n    vec3 b = normalize(vMatrix[3].xyz - p);\n"
                                "    vec3 d = normalize(cameraPosition - p);\n    c = vec4(a + b + d, 1.0);\n";
    out = made(fragment_pair(u + "uniform mat4 vMatrix;\n", cameras), RepairEdit::change_space, Stage::fragment);
    EXPECT_TRUE(any_has(out, "vec3 a = normalize(cameraPosition - p);"));
    EXPECT_TRUE(any_has(out, "vec3 b = normalize(cameraPosition - p);"));
    // The camera at the origin only where some of the lighting is in view space.
    EXPECT_FALSE(any_has(out, "vec3 d = normalize(-p);"));
    EXPECT_TRUE(any_has(made(fragment_pair(u + "uniform mat4 vMatrix;\n", cameras, false), RepairEdit::change_space,
                             Stage::fragment),
                        "vec3 d = normalize(-p);"));
    // A light position already in a difference is left alone; a direction is never given a position.
    EXPECT_FALSE(any_has(out, "lightPosition - p - p"));
    EXPECT_FALSE(any_has(out, "lightDirection - p"));
}

TEST(RepairSpaceEdits, CameraDeclaredWhereTheStageLacksIt) {
    const auto out =
        made(fragment_pair(kLight + "uniform mat4 vMatrix;\n", "    c = vec4(normalize(vMatrix[3].xyz - p), 1.0);\n"),
             RepairEdit::change_space, Stage::fragment);
    EXPECT_TRUE(any_has(out, "uniform vec3 lightPosition; uniform vec3 cameraPosition;\n"));
    EXPECT_TRUE(any_has(out, "c = vec4(normalize(cameraPosition - p), 1.0);"));
}

TEST(RepairSpaceEdits, InverseGetsItsTranspose) {
    const ShaderPair p = vertex_pair("    vn = inverse(mat3(mMatrix)) * vertexNormal;\n    vp = vertexPosition;\n"
                                     "    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);\n");
    const auto out = made(p, RepairEdit::inverse_transpose_normal, Stage::vertex);
    EXPECT_TRUE(any_has(out, "vn = transpose(inverse(mat3(mMatrix))) * vertexNormal;"));
    // An inverse already transposed is not transposed again.
    const auto done = made(vertex_pair("    vn = transpose(inverse(mat3(mMatrix))) * vertexNormal;\n"
                                       "    vp = vertexPosition;\n    gl_Position = vec4(vp, 1.0);\n"),
                           RepairEdit::inverse_transpose_normal, Stage::vertex);
    EXPECT_FALSE(any_has(done, "transpose(transpose(inverse"));
}

TEST(RepairSpaceEdits, NothingInACommentOrADisabledRegion) {
    const ShaderPair p = vertex_pair("    // vn = vertexNormal;\n#if 0\n    vn = vertexNormal;\n#endif\n"
                                     "    vn = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);\n"
                                     "    vp = (mMatrix * vec4(vertexPosition, 1.0)).xyz;\n"
                                     "    gl_Position = pMatrix * vMatrix * vec4(vp, 1.0);\n");
    const auto out = made(p, RepairEdit::change_space, Stage::vertex);
    EXPECT_FALSE(any_has(out, "\n    vn = transpose(inverse(mat3(mMatrix))) * vertexNormal;\n#endif"));
    EXPECT_FALSE(any_has(out, "// vn = transpose"));
}

}  // namespace
}  // namespace glint
