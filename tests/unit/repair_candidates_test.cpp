// The repair search's candidate edits (harness/repair/repair_candidates.hpp):
// each family finds its place on the student's tokens, keeps every line on its
// number, and never edits a comment, a directive or a conditional region.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "repair/repair_candidates.hpp"
#include "shader/glsl_tokens.hpp"

namespace glint {
namespace {

const std::string kVert = "#version 300 es\nin vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n";

ShaderPair pair(const std::string& frag) { return {{"s.vert", kVert, 0}, {"s.frag", frag, 0}}; }

Reflection uniforms(std::initializer_list<std::pair<const char*, GlslType>> us) {
    Reflection r;
    for (const auto& [n, t] : us) r.uniforms.push_back({n, t, 0, 1});
    return r;
}

// The fragment texts every candidate of `kind` produces.
std::vector<std::string> results(const ShaderPair& p, const Reflection& r, RepairEdit kind) {
    std::vector<std::string> out;
    for (const CandidateEdit& e : repair_candidates(p, r)) {
        if (e.kind != kind) continue;
        const ShaderPair edited = apply_edits(p, {&e});
        EXPECT_EQ(count_line_ends(edited.fragment.text), count_line_ends(p.fragment.text));
        EXPECT_EQ(count_line_ends(edited.vertex.text), count_line_ends(p.vertex.text));
        out.push_back(edited.fragment.text);
    }
    return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

TEST(RepairCandidates, NormalizeWrapsAnInterpolatedRead) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 vn;\nout vec4 c;\n"
                          "void main() {\n  vec3 n = vn;\n  c = vec4(n, 1.0);\n}\n";
    const auto out = results(pair(f), {}, RepairEdit::normalize_read);
    EXPECT_TRUE(has(out, "#version 300 es\nprecision highp float;\nin vec3 vn;\nout vec4 c;\n"
                         "void main() {\n  vec3 n = normalize(vn);\n  c = vec4(n, 1.0);\n}\n"));
    // The declaration is not a read.
    for (const auto& s : out) EXPECT_EQ(s.find("in vec3 normalize"), std::string::npos);
}

TEST(RepairCandidates, NormalizeLeavesANormalizedReadAlone) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 vn;\nout vec4 c;\n"
                          "void main() { c = vec4(normalize(vn), 1.0); }\n";
    for (const auto& s : results(pair(f), {}, RepairEdit::normalize_read))
        EXPECT_EQ(s.find("normalize(normalize(vn))"), std::string::npos);
}

TEST(RepairCandidates, ReflectSwappedAndNegated) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 n;\nin vec3 l;\nout vec4 c;\n"
                          "void main() { vec3 r = reflect(l, n); c = vec4(r, 1.0); }\n";
    const auto swapped = results(pair(f), {}, RepairEdit::swap_reflect_arguments);
    ASSERT_EQ(swapped.size(), 1u);
    EXPECT_NE(swapped[0].find("reflect(n, l)"), std::string::npos);
    const auto negated = results(pair(f), {}, RepairEdit::negate_reflect_incident);
    ASSERT_EQ(negated.size(), 1u);
    EXPECT_NE(negated[0].find("reflect(-(l), n)"), std::string::npos);
}

TEST(RepairCandidates, ReverseDifferenceOfALightVector) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 p;\nuniform vec3 lightPosition;\n"
                          "out vec4 c;\nvoid main() { vec3 l = normalize(p - lightPosition); c = vec4(l, 1.0); }\n";
    const auto out = results(pair(f), uniforms({{"lightPosition", GlslType::vec3}}), RepairEdit::reverse_difference);
    bool found = false;
    for (const auto& s : out) found |= s.find("normalize(lightPosition - p)") != std::string::npos;
    EXPECT_TRUE(found);
    // A product's factor is not one side of a difference: `2.0 * a - b` is not reversed as `b - a`.
    const std::string g = "#version 300 es\nprecision highp float;\nin vec3 a;\nin vec3 b;\nout vec4 c;\n"
                          "void main() { c = vec4(2.0 * a - b, 1.0); }\n";
    EXPECT_TRUE(results(pair(g), {}, RepairEdit::reverse_difference).empty());
}

TEST(RepairCandidates, SwapUniformKeepsItsType) {
    const std::string f = "#version 300 es\nprecision highp float;\nuniform float kd;\nuniform float ks;\n"
                          "uniform vec3 objectColor;\nout vec4 c;\nvoid main() { c = vec4(ks * objectColor, 1.0); }\n";
    const auto r = uniforms({{"kd", GlslType::float_}, {"ks", GlslType::float_}, {"objectColor", GlslType::vec3}});
    const auto out = results(pair(f), r, RepairEdit::swap_uniform);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NE(out[0].find("vec4(kd * objectColor"), std::string::npos);
}

TEST(RepairCandidates, ClampDotAndAlpha) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 n;\nin vec3 l;\nout vec4 c;\n"
                          "void main() { float d = abs(dot(n, l)); c = vec4(vec3(d), 0.5); }\n";
    const auto clamped = results(pair(f), {}, RepairEdit::clamp_dot);
    ASSERT_EQ(clamped.size(), 1u);
    EXPECT_NE(clamped[0].find("max(dot(n, l), 0.0)"), std::string::npos);
    const auto alpha = results(pair(f), {}, RepairEdit::alpha_one);
    ASSERT_EQ(alpha.size(), 1u);
    EXPECT_NE(alpha[0].find("vec4(vec3(d), 1.0)"), std::string::npos);
}

TEST(RepairCandidates, DropGammaPow) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 k;\nout vec4 c;\n"
                          "void main() { c = vec4(pow(k, vec3(1.0 / 2.2)), 1.0); }\n";
    const auto out = results(pair(f), {}, RepairEdit::drop_gamma_pow);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NE(out[0].find("vec4((k), 1.0)"), std::string::npos);
}

TEST(RepairCandidates, NothingInCommentsDirectivesOrConditionals) {
    // The only dot() is in a comment, a macro and a disabled region: no candidate touches them.
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 n;\nout vec4 c;\n"
                          "#define D dot(n, n)\n// float x = dot(n, n);\n#if 0\nfloat y = dot(n, n);\n#endif\n"
                          "void main() { c = vec4(n, 1.0); }\n";
    EXPECT_TRUE(results(pair(f), {}, RepairEdit::clamp_dot).empty());
}

TEST(RepairCandidates, PlaceIsTheStudentsLine) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 vn;\nout vec4 c;\n"
                          "void main() {\n    vec3 n = vn;\n  c = vec4(n, 1.0);\n}\n";
    const ShaderPair p = pair(f);
    for (const CandidateEdit& e : repair_candidates(p, {})) {
        if (e.kind != RepairEdit::normalize_read) continue;
        const ShaderPair edited = apply_edits(p, {&e});
        const EditPlace place = place_of(e, p, edited);
        if (place.line != 6) continue;
        EXPECT_EQ(place.before, "vec3 n = vn;");
        EXPECT_EQ(place.after, "vec3 n = normalize(vn);");
        EXPECT_EQ(place.column, 14);
        return;
    }
    FAIL() << "no normalize candidate on line 6";
}

TEST(RepairCandidates, OverlappingEditsAreRefused) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 n;\nin vec3 l;\nout vec4 c;\n"
                          "void main() { vec3 r = reflect(l, n); c = vec4(r, 1.0); }\n";
    const auto all = repair_candidates(pair(f), {});
    const CandidateEdit* swap = nullptr;
    const CandidateEdit* negate = nullptr;
    for (const auto& e : all) {
        if (e.kind == RepairEdit::swap_reflect_arguments) swap = &e;
        if (e.kind == RepairEdit::negate_reflect_incident) negate = &e;
    }
    ASSERT_TRUE(swap && negate);
    EXPECT_THROW(apply_edits(pair(f), {swap, negate}), std::invalid_argument);
}

// The fragment head of the ambient tests: ka, objectColor and lightColor declared.
const std::string kAmbientHead = "#version 300 es\nprecision highp float;\nuniform float ka;\nuniform float kd;\n"
                                 "uniform vec3 objectColor;\nuniform vec3 lightColor;\nin float d;\nout vec4 c;\n";

TEST(RepairCandidates, AddAmbientWhereNoStageReadsKa) {
    const std::string f = kAmbientHead + "void main() {\n  vec3 r = (kd * d + 0.5) * lightColor;\n  c = vec4(r, 1.0);\n}\n";
    const auto out = results(pair(f), {}, RepairEdit::add_ambient);
    // Into the parenthesised sum, and onto the output's colour.
    EXPECT_TRUE(has(out, kAmbientHead + "void main() {\n  vec3 r = (ka * objectColor + kd * d + 0.5) * lightColor;\n"
                                        "  c = vec4(r, 1.0);\n}\n"));
    EXPECT_TRUE(has(out, kAmbientHead + "void main() {\n  vec3 r = (kd * d + 0.5) * lightColor;\n"
                                        "  c = vec4(r + ka * objectColor * lightColor, 1.0);\n}\n"));
    // A shader that reads ka already has an ambient term: none is added.
    const std::string g = kAmbientHead + "void main() { c = vec4((ka + kd * d) * objectColor * lightColor, 1.0); }\n";
    EXPECT_TRUE(results(pair(g), {}, RepairEdit::add_ambient).empty());
    // Nor where the shader declares no ambient coefficient (Lambert's uniforms).
    const std::string h = "#version 300 es\nprecision highp float;\nuniform vec3 objectColor;\nin float d;\nout vec4 c;\n"
                          "void main() { c = vec4((d + 0.5) * objectColor, 1.0); }\n";
    EXPECT_TRUE(results(pair(h), {}, RepairEdit::add_ambient).empty());
}

TEST(RepairCandidates, AddAmbientInsideTheDiffuseFactor) {
    const std::string f = kAmbientHead + "void main() { c = vec4(d * objectColor * lightColor, 1.0); }\n";
    const auto out = results(pair(f), {}, RepairEdit::add_ambient);
    EXPECT_TRUE(has(out, kAmbientHead + "void main() { c = vec4((ka + d) * objectColor * lightColor, 1.0); }\n"));
}

TEST(RepairCandidates, RemoveAmbientTermAndStatement) {
    const std::string f = kAmbientHead + "void main() {\n  float Ia = ka;\n  vec3 r = (Ia + kd * d) * objectColor;\n"
                                         "  r += Ia * objectColor * lightColor;\n  c = vec4(r, 1.0);\n}\n";
    const auto out = results(pair(f), {}, RepairEdit::remove_ambient);
    // The second ambient statement dropped, its line kept.
    EXPECT_TRUE(has(out, kAmbientHead + "void main() {\n  float Ia = ka;\n  vec3 r = (Ia + kd * d) * objectColor;\n"
                                        "  \n  c = vec4(r, 1.0);\n}\n"));
    // The term of the sum dropped with its `+`.
    EXPECT_TRUE(has(out, kAmbientHead + "void main() {\n  float Ia = ka;\n  vec3 r = (kd * d) * objectColor;\n"
                                        "  r += Ia * objectColor * lightColor;\n  c = vec4(r, 1.0);\n}\n"));
    // A term without an ambient read is never dropped.
    for (const auto& s : out) EXPECT_NE(s.find("kd * d"), std::string::npos);
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// ---- edits1 (issue 20): negate_vector, swap_variable and the shaped factor,
// clamp, alpha and ambient edits.

const std::string kLightHead = "#version 300 es\nprecision highp float;\nin vec3 p;\nin vec3 vn;\n"
                               "uniform vec3 lightPosition;\nuniform vec3 lightDirection;\nuniform bool directionalLight;\n"
                               "uniform vec3 cameraPosition;\nout vec4 c;\n";

TEST(RepairCandidates, NegateVectorReversesEveryBranchOfTheLightVector) {
    const std::string body = "void main() {\n  vec3 l = directionalLight ? -normalize(lightDirection) : normalize(p - lightPosition);\n"
                             "  vec3 v = normalize(cameraPosition - p);\n  c = vec4(l + v, 1.0);\n}\n";
    const auto out = results(pair(kLightHead + body), {}, RepairEdit::negate_vector);
    EXPECT_TRUE(has(out, kLightHead + "void main() {\n  vec3 l = directionalLight ? normalize(lightDirection) : "
                                      "normalize(lightPosition - p);\n  vec3 v = normalize(cameraPosition - p);\n"
                                      "  c = vec4(l + v, 1.0);\n}\n"));
    // The view vector reads no light uniform: it is never negated.
    for (const auto& s : out) EXPECT_EQ(s.find("p - cameraPosition"), std::string::npos) << s;
    ASSERT_EQ(out.size(), 1u);
}

TEST(RepairCandidates, NegateVectorTakesEveryAssignmentOfTheLightVector) {
    const std::string body = "void main() {\n  vec3 l;\n  if (directionalLight) l = -lightDirection;\n"
                             "  else l = p - lightPosition;\n  c = vec4(l, 1.0);\n}\n";
    const auto out = results(pair(kLightHead + body), {}, RepairEdit::negate_vector);
    ASSERT_EQ(out.size(), 1u);  // both assignments in one edit
    EXPECT_EQ(out[0], kLightHead + "void main() {\n  vec3 l;\n  if (directionalLight) l = lightDirection;\n"
                                   "  else l = lightPosition - p;\n  c = vec4(l, 1.0);\n}\n");
}

TEST(RepairCandidates, AnEditOfTwoLinesShowsBoth) {
    const std::string body = "void main() {\n  vec3 l = directionalLight ? -normalize(lightDirection)\n"
                             "                        : normalize(p - lightPosition);\n  c = vec4(l, 1.0);\n}\n";
    const ShaderPair p = pair(kLightHead + body);
    for (const CandidateEdit& e : repair_candidates(p, {})) {
        if (e.kind != RepairEdit::negate_vector) continue;
        const auto places = places_of(e, p, apply_edits(p, {&e}));
        ASSERT_EQ(places.size(), 2u);
        EXPECT_EQ(places[0].after, "vec3 l = directionalLight ? normalize(lightDirection)");
        EXPECT_EQ(places[1].after, ": normalize(lightPosition - p);");
        EXPECT_EQ(places[1].line, places[0].line + 1);
        return;
    }
    FAIL() << "no negate_vector candidate";
}

TEST(RepairCandidates, NegateVectorSwapsACrossProductButNotInCommentsOrDirectives) {
    const std::string f = "#version 300 es\nprecision highp float;\nin vec3 p;\nout vec4 c;\n"
                          "#define N cross(dFdx(p), dFdy(p))\n// vec3 m = cross(dFdy(p), dFdx(p));\n"
                          "void main() { vec3 n = normalize(cross(dFdy(p), dFdx(p))); c = vec4(n, 1.0); }\n";
    const auto out = results(pair(f), {}, RepairEdit::negate_vector);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NE(out[0].find("vec3 n = normalize(cross(dFdx(p), dFdy(p)))"), std::string::npos);
    EXPECT_NE(out[0].find("#define N cross(dFdx(p), dFdy(p))"), std::string::npos);
    EXPECT_NE(out[0].find("// vec3 m = cross(dFdy(p), dFdx(p));"), std::string::npos);
}

TEST(RepairCandidates, SwapVariableBetweenPhongAndBlinnPhong) {
    const std::string blinn = kLightHead + "void main() {\n  vec3 n = normalize(vn);\n  vec3 l = normalize(lightPosition - p);\n"
                                           "  vec3 v = normalize(cameraPosition - p);\n  vec3 h = normalize(l + v);\n"
                                           "  c = vec4(vec3(dot(n, h)), 1.0);\n}\n";
    const auto to_phong = results(pair(blinn), {}, RepairEdit::swap_variable);
    bool phong = false;
    for (const auto& s : to_phong) phong |= s.find("dot(reflect(-l, n), v)") != std::string::npos;
    EXPECT_TRUE(phong);
    const std::string ph = kLightHead + "void main() {\n  vec3 n = normalize(vn);\n  vec3 l = normalize(lightPosition - p);\n"
                                        "  vec3 v = normalize(cameraPosition - p);\n  vec3 r = reflect(-l, n);\n"
                                        "  c = vec4(vec3(dot(r, v)), 1.0);\n}\n";
    const auto to_blinn = results(pair(ph), {}, RepairEdit::swap_variable);
    bool blinned = false;
    for (const auto& s : to_blinn) blinned |= s.find("dot(n, normalize(l + v))") != std::string::npos;
    EXPECT_TRUE(blinned);
    // dot(n, l) of a diffuse term is neither model's specular: nothing swaps it.
    const std::string diffuse = kLightHead + "void main() {\n  vec3 n = normalize(vn);\n  vec3 l = normalize(lightPosition - p);\n"
                                             "  c = vec4(vec3(dot(n, l)), 1.0);\n}\n";
    EXPECT_TRUE(results(pair(diffuse), {}, RepairEdit::swap_variable).empty());
}

TEST(RepairCandidates, SwapVariableInADotWithItselfAndInTheReflectionFormula) {
    const std::string f = kLightHead + "void main() {\n  vec3 n = normalize(vn);\n  vec3 l = normalize(lightPosition - p);\n"
                                       "  vec3 r = 2.0 * dot(n, l) * l - n;\n  c = vec4(vec3(dot(n, n)) + r, 1.0);\n}\n";
    const auto out = results(pair(f), {}, RepairEdit::swap_variable);
    bool self = false, formula = false;
    for (const auto& s : out) {
        self |= s.find("vec3(dot(n, l)) + r") != std::string::npos;
        formula |= s.find("2.0 * dot(n, l) * n - l") != std::string::npos;
    }
    EXPECT_TRUE(self);
    EXPECT_TRUE(formula);
}

TEST(RepairCandidates, SwapVariableInEveryDerivativeAndAFaceNormalForAnInterpolatedOne) {
    const std::string head = "#version 300 es\nprecision highp float;\nin vec3 vPos;\nin vec3 vNormal;\nout vec4 c;\n";
    const std::string f = head + "void main() {\n  vec3 dx = dFdx(vNormal);\n  vec3 dy = dFdy(vNormal);\n"
                                 "  c = vec4(normalize(cross(dx, dy)), 1.0);\n}\n";
    const auto out = results(pair(f), {}, RepairEdit::swap_variable);
    EXPECT_TRUE(has(out, head + "void main() {\n  vec3 dx = dFdx(vPos);\n  vec3 dy = dFdy(vPos);\n"
                                "  c = vec4(normalize(cross(dx, dy)), 1.0);\n}\n"));
    const std::string g = head + "void main() { c = vec4(normalize(vNormal), 1.0); }\n";
    const auto face = results(pair(g), {}, RepairEdit::swap_variable);
    EXPECT_TRUE(has(face, head + "void main() { c = vec4(normalize(cross(dFdx(vPos), dFdy(vPos))), 1.0); }\n"));
    // A stage that already takes derivatives keeps its interpolated reads.
    const std::string h = head + "void main() { vec3 d = dFdx(vPos); c = vec4(normalize(vNormal) + d, 1.0); }\n";
    for (const auto& s : results(pair(h), {}, RepairEdit::swap_variable)) EXPECT_EQ(s.find("cross("), std::string::npos);
}

const std::string kCoefHead = "#version 300 es\nprecision highp float;\nin float d;\nin float e;\n"
                              "uniform float kd;\nuniform float ks;\nuniform float shininess;\nuniform vec3 lightColor;\nout vec4 c;\n";

TEST(RepairCandidates, AddFactorOfACoefficientAndOutOfThePow) {
    const std::string f = kCoefHead + "void main() {\n  float I_d = max(dot(vec3(d), vec3(e)), 0.0);\n"
                                      "  float I_s = pow(ks * e, shininess);\n  c = vec4(vec3(I_d + I_s) * lightColor, 1.0);\n}\n";
    const auto out = results(pair(f), {}, RepairEdit::add_factor);
    EXPECT_TRUE(has(out, kCoefHead + "void main() {\n  float I_d = kd * max(dot(vec3(d), vec3(e)), 0.0);\n"
                                     "  float I_s = pow(ks * e, shininess);\n  c = vec4(vec3(I_d + I_s) * lightColor, 1.0);\n}\n"));
    EXPECT_TRUE(has(out, kCoefHead + "void main() {\n  float I_d = max(dot(vec3(d), vec3(e)), 0.0);\n"
                                     "  float I_s = ks * pow(e, shininess);\n  c = vec4(vec3(I_d + I_s) * lightColor, 1.0);\n}\n"));
    // I_s reads ks already: no second ks; and lightColor is read, so it is not added to the output.
    for (const auto& s : out) {
        EXPECT_EQ(s.find("ks * pow(ks"), std::string::npos);
        EXPECT_EQ(s.find(") * lightColor * lightColor"), std::string::npos);
    }
}

TEST(RepairCandidates, AddFactorLightColourOnTheOutputOnlyWhereItIsNeverRead) {
    const std::string f = kCoefHead + "void main() { c = vec4(vec3(kd * d) + vec3(ks * e), 1.0); }\n";
    EXPECT_TRUE(has(results(pair(f), {}, RepairEdit::add_factor),
                    kCoefHead + "void main() { c = vec4((vec3(kd * d) + vec3(ks * e)) * lightColor, 1.0); }\n"));
}

TEST(RepairCandidates, SwapCoefficientsAtOnce) {
    const std::string f = kCoefHead + "void main() { c = vec4(vec3(ks * d + kd * e) * lightColor, 1.0); }\n";
    EXPECT_TRUE(has(results(pair(f), {}, RepairEdit::swap_uniform),
                    kCoefHead + "void main() { c = vec4(vec3(kd * d + ks * e) * lightColor, 1.0); }\n"));
}

TEST(RepairCandidates, UntintHalfLambertAlphaOfASum) {
    const std::string f = kCoefHead + "void main() { c = vec4(vec3(d) * vec3(1.0, 0.8, 0.6) * vec3(1.0), 1.0); }\n";
    const auto untinted = results(pair(f), {}, RepairEdit::remove_factor);
    EXPECT_TRUE(has(untinted, kCoefHead + "void main() { c = vec4(vec3(d) * vec3(1.0) * vec3(1.0), 1.0); }\n"));
    const std::string g = kLightHead + "void main() { vec3 n = normalize(vn); float i = dot(n, p) * 0.5 + 0.5; c = vec4(vec3(i), 1.0); }\n";
    EXPECT_TRUE(has(results(pair(g), {}, RepairEdit::clamp_dot),
                    kLightHead + "void main() { vec3 n = normalize(vn); float i = max(dot(n, p), 0.0); c = vec4(vec3(i), 1.0); }\n"));
    const std::string h = kCoefHead + "void main() { c = d * vec4(lightColor, 1.0) + e * vec4(lightColor, 1.0); }\n";
    const auto alpha = results(pair(h), {}, RepairEdit::alpha_one);
    EXPECT_TRUE(has(alpha, kCoefHead + "void main() { c = vec4((d * vec4(lightColor, 1.0) + e * vec4(lightColor, 1.0)).rgb, 1.0); }\n"));
    // An output built by vec4(rgb, 1.0) already has its alpha.
    const std::string k = kCoefHead + "void main() { c = vec4(lightColor * d, 1.0); }\n";
    EXPECT_TRUE(results(pair(k), {}, RepairEdit::alpha_one).empty());
}

TEST(RepairCandidates, RemoveAnAmbientLocalWhereNoCoefficientIsDeclared) {
    const std::string head = "#version 300 es\nprecision highp float;\nin float d;\nuniform vec3 objectColor;\nout vec4 c;\n";
    const std::string f = head + "void main() {\n  vec3 ambient = 0.1 * objectColor;\n  c = vec4(ambient + d * objectColor, 1.0);\n}\n";
    EXPECT_TRUE(has(results(pair(f), {}, RepairEdit::remove_ambient),
                    head + "void main() {\n  vec3 ambient = 0.1 * objectColor;\n  c = vec4(d * objectColor, 1.0);\n}\n"));
    const std::string g = head + "void main() {\n  vec3 glow = 0.1 * objectColor;\n  c = vec4(glow + d * objectColor, 1.0);\n}\n";
    EXPECT_TRUE(results(pair(g), {}, RepairEdit::remove_ambient).empty());
}

TEST(RepairCandidates, LiteralToAUniformTheShaderDeclaresButNeverReads) {
    const std::string f = kCoefHead + "void main() { c = vec4(vec3(kd * d + ks * pow(e, 16.0)) * lightColor, 1.0); }\n";
    // Reflection lists only active uniforms: shininess, never read, is not among them.
    const auto r = uniforms({{"kd", GlslType::float_}, {"ks", GlslType::float_}, {"lightColor", GlslType::vec3}});
    EXPECT_TRUE(has(results(pair(f), r, RepairEdit::literal_to_uniform),
                    kCoefHead + "void main() { c = vec4(vec3(kd * d + ks * pow(e, shininess)) * lightColor, 1.0); }\n"));
}

}  // namespace
}  // namespace glint
