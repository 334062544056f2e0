// Issue 9's bindings and source handling: --bind expressions, the vec4 and
// mat4 forms of semantics, headlights, the contract's undefined uniforms,
// samplers, precision promotion and three.js's prelude.
#include <algorithm>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "scene/bind_expression.hpp"
#include "scene/binding.hpp"
#include "scene/param_overrides.hpp"
#include "scene/semantics.hpp"
#include "shader/convention.hpp"
#include "shader/precision.hpp"
#include "shader/shader_source.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

using Data = std::vector<double>;

Scene phong_scene() {
    Scene s;
    s.task = Task::phong;
    s.light.type = LightType::point;
    s.light.position = {1.0, 2.0, 3.0};
    s.light.color = glm::dvec3(0.5, 1.0, 1.0);
    s.material.object_color = {0.2, 0.4, 0.8};
    s.material.ka = 0.1;
    s.material.kd = 0.7;
    s.material.ks = 0.3;
    s.material.shininess = 16.0;
    s.camera.position = {0.0, 1.0, 5.0};
    s.model.scale = {2.0, 1.0, 0.5};
    s.model.position = {1.0, 0.0, -1.0};
    return s;
}

std::string error_of(std::string_view text) {
    try {
        BindExpression::parse(text, "--bind x=" + std::string(text));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(BindExpression, ComponentOfANameWithSpaces) {
    const Scene s = phong_scene();
    for (std::string_view text : {"Light Position.y", "\"Light Position\".y", "light position . y"}) {
        const BindExpression e = BindExpression::parse(text, "--bind");
        EXPECT_EQ(e.size(), 1) << text;
        EXPECT_EQ(*e.evaluate(s), Data{2.0}) << text;
    }
}

TEST(BindExpression, ProductsScalarsAndNegation) {
    const Scene s = phong_scene();
    const auto ambient = BindExpression::parse("Ambient*Object Color*Light Color", "--bind").evaluate(s);
    ASSERT_TRUE(ambient);
    EXPECT_NEAR((*ambient)[0], 0.1 * 0.2 * 0.5, 1e-15);
    EXPECT_NEAR((*ambient)[2], 0.1 * 0.8 * 1.0, 1e-15);
    EXPECT_EQ(*BindExpression::parse("255*Object Color", "--bind").evaluate(s), (Data{51.0, 102.0, 204.0}));
    EXPECT_EQ(*BindExpression::parse("-Light Position", "--bind").evaluate(s), (Data{-1.0, -2.0, -3.0}));
    EXPECT_EQ(*BindExpression::parse("Light Position.zyx * 2", "--bind").evaluate(s), (Data{6.0, 4.0, 2.0}));
}

TEST(BindExpression, AnUndefinedSemanticLeavesNoValue) {
    Scene s = phong_scene();
    s.material.ks.reset();
    EXPECT_FALSE(BindExpression::parse("Specular*Light Color", "--bind").evaluate(s));
}

TEST(BindExpression, ErrorsShowWhereParsingStopped) {
    const std::string unknown = error_of("Ambient*Objekt Color");
    EXPECT_NE(unknown.find("\"Objekt Color\" is not a uniform semantic (at column 9)"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("\n    Ambient*Objekt Color\n            ^"), std::string::npos) << unknown;
    EXPECT_NE(error_of("Light Position.q").find("has no component q"), std::string::npos);
    EXPECT_NE(error_of("Object Color*").find("after this"), std::string::npos);
    EXPECT_NE(error_of("Object Color+Light Color").find("expected '*', '/' or the end (at column 13)"), std::string::npos);
    EXPECT_NE(error_of("Directional Light?*2").find("is a bool"), std::string::npos);
    EXPECT_NE(error_of("Object Color*Light Position.xy").find("a vec3 times a vec2"), std::string::npos);
    EXPECT_NE(error_of("\"Light Position").find("unterminated quote"), std::string::npos);
}

TEST(BindExpression, Vec4WOnlyWhenTheVectorsAgree) {
    EXPECT_EQ(BindExpression::parse("-Light Direction", "b").vec4_w(), 0.0);
    EXPECT_EQ(BindExpression::parse("255*Object Color", "b").vec4_w(), 1.0);
    EXPECT_FALSE(BindExpression::parse("Light Direction*Light Position", "b").vec4_w());
    EXPECT_FALSE(BindExpression::parse("Light Position.zyx", "b").vec4_w());
}

TEST(SemanticForms, Vec3AsVec4TakesTheRightW) {
    const Scene s = phong_scene();
    EXPECT_EQ(evaluate_as(*find_semantic("Light Position"), GlslType::vec4, s)->data, (Data{1.0, 2.0, 3.0, 1.0}));
    EXPECT_EQ(evaluate_as(*find_semantic("Object Color"), GlslType::vec4, s)->data, (Data{0.2, 0.4, 0.8, 1.0}));
    Scene d = s;
    d.light.type = LightType::directional;
    d.light.direction = {0.0, 1.0, 0.0};
    EXPECT_EQ(evaluate_as(*find_semantic("Light Direction"), GlslType::vec4, d)->data, (Data{0.0, 1.0, 0.0, 0.0}));
    EXPECT_FALSE(provides(*find_semantic("Model Scale"), GlslType::vec4));  // neither a point, a direction nor a colour
}

TEST(SemanticForms, NormalMatrixAsMat4IsTheInverseTranspose) {
    const Scene s = phong_scene();
    const auto v = evaluate_as(*find_semantic("Normal Matrix"), GlslType::mat4, s);
    ASSERT_TRUE(v);
    const glm::dmat4 expected = glm::transpose(glm::inverse(s.model_matrix()));
    for (int i = 0; i < 16; ++i) EXPECT_NEAR(v->data[size_t(i)], glm::value_ptr(expected)[i], 1e-12) << i;
    // Its upper 3x3 is the mat3 form.
    const auto m3 = find_semantic("Normal Matrix")->evaluate(s);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(m3->data[size_t(c * 3 + r)], v->data[size_t(c * 4 + r)], 1e-12);
    EXPECT_TRUE(provides(*find_semantic("View Normal Matrix"), GlslType::mat4));
    EXPECT_TRUE(provides(*find_semantic("Model View Matrix"), GlslType::mat3));
    EXPECT_FALSE(provides(*find_semantic("Projection Matrix"), GlslType::mat3));
}

ReflectedVariable var(std::string name, GlslType type) { return {std::move(name), type, 0, 1}; }

TEST(ResolveBindingForms, Vec4UniformsAndExpressions) {
    Reflection r;
    r.uniforms = {var("lightPosition", GlslType::vec4), var("lx", GlslType::float_), var("amb", GlslType::vec4)};
    const Binding b = resolve_binding(r, {{"lx", "Light Position.x"}, {"amb", "Ambient*Object Color"}});
    EXPECT_EQ(light_support(b), LightSupport::point);  // the expression binds Light Position too
    const auto values = evaluate_uniforms(b, phong_scene());
    ASSERT_EQ(values.size(), 3u);
    EXPECT_EQ(values[0].value.data, (Data{1.0, 2.0, 3.0, 1.0}));
    EXPECT_EQ(values[1].value.data, Data{1.0});
    EXPECT_NEAR(values[2].value.data[2], 0.08, 1e-15);
    EXPECT_EQ(values[2].value.data[3], 1.0);
}

TEST(ResolveBindingForms, BadExpressionIsAnInputError) {
    Reflection r;
    r.uniforms = {var("c", GlslType::vec3)};
    try {
        resolve_binding(r, {{"c", "Ambient*Objekt Color"}});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("(at column 9)"), std::string::npos) << e.what();
    }
}

TEST(ResolveBindingForms, HeadlightTakesEveryCase) {
    Reflection r;
    r.uniforms = {var("eyeLight", GlslType::vec3)};
    const Binding b = resolve_binding(r, {{"eyeLight", "Headlight Position"}});
    EXPECT_TRUE(b.headlight());
    EXPECT_TRUE(supports(light_support(b), LightType::directional));
    Scene s = phong_scene();
    move_light_to_camera(s);
    EXPECT_EQ(s.light.position, s.camera.position);
    EXPECT_EQ(s.light.type, LightType::point);
}

TEST(ResolveBindingForms, UndefinedContractUniformIsZeroWithAWarning) {
    Reflection r;
    r.uniforms = {var("ks", GlslType::float_), var("objectColor", GlslType::vec3)};
    const Binding b = resolve_binding(r, {});
    Scene lambert = phong_scene();
    lambert.task = Task::lambert;
    lambert.material.ks.reset();
    std::vector<std::string> warnings;
    const auto values = evaluate_uniforms(b, lambert, &warnings);
    EXPECT_EQ(values[0].value.data, Data{0.0});
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("task lambert does not define ks (Specular)"), std::string::npos) << warnings[0];
    // Bound by --bind, the same gap is the grader's mistake.
    const Binding explicit_bind = resolve_binding(r, {{"ks", "Specular"}});
    EXPECT_THROW(evaluate_uniforms(explicit_bind, lambert), InputError);
}

TEST(ResolveBindingForms, SamplersTakeAConstantTextureOrCannotBeChecked) {
    Reflection r;
    r.uniforms = {var("diffuseMap", GlslType::sampler2d)};
    const Binding unbound = resolve_binding(r, {});
    EXPECT_EQ(unbound.unbound_samplers, std::vector<std::string>{"diffuseMap"});
    EXPECT_NE(unbound.cannot_check_reason().find("--bind diffuseMap=1,1,1"), std::string::npos);
    const Binding white = resolve_binding(r, {{"diffuseMap", "1,1,1"}});
    ASSERT_EQ(white.textures.size(), 1u);
    EXPECT_EQ(white.textures[0].rgba[3], 1.0);
    EXPECT_TRUE(white.cannot_check_reason().empty());
    EXPECT_THROW(resolve_binding(r, {{"diffuseMap", "1.5,0,0"}}), InputError);
    EXPECT_THROW(resolve_binding(r, {{"diffuseMap", "Light Position"}}), InputError);  // a colour semantic binds (issue 24)
}

TEST(ThreeJsNames, BindByDefaultOnlyUnderTheConvention) {
    EXPECT_EQ(default_semantic_for("normalMatrix", Convention::three)->name, "View Normal Matrix");
    EXPECT_EQ(default_semantic_for("position", Convention::three_raw)->name, "Vertex Position");
    EXPECT_EQ(default_semantic_for("modelViewMatrix"), nullptr);
    EXPECT_EQ(default_semantic_for("cameraPosition", Convention::three)->name, "Camera Position");
}

TEST(ParamLightAtCamera, ParsesAndMovesEachCasesLight) {
    const ParamOverrides p = parse_param_flags({"light.position=camera"}, Task::phong);
    EXPECT_TRUE(p.light_at_camera);
    EXPECT_EQ(p.describe(), "light.position=camera");
    Scene s = phong_scene();
    s.light.type = LightType::directional;
    apply_param_overrides(p, s);
    EXPECT_EQ(s.light.type, LightType::point);
    EXPECT_EQ(s.light.position, s.camera.position);
    EXPECT_THROW(parse_param_flags({"light.position=eye"}, Task::phong), InputError);
}

TEST(Precision, PromotionKeepsLinesAndComments) {
    const std::string src =
        "precision mediump float; // mediump stays in comments\n"
        "/* lowp\n too */ uniform lowp vec3 c;\n"
        "varying mediump vec3 mediumpish; vec3 lowpass;\n";
    const std::string out = promote_precision(src);
    EXPECT_EQ(out,
              "precision highp float; // mediump stays in comments\n"
              "/* lowp\n too */ uniform highp vec3 c;\n"
              "varying highp vec3 mediumpish; vec3 lowpass;\n");
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), std::count(src.begin(), src.end(), '\n'));
    EXPECT_TRUE(asks_for_reduced_precision(src));
    EXPECT_FALSE(asks_for_reduced_precision("precision highp float; // not mediump\nvec3 lowpass;"));
}

TEST(ThreeJsPrelude, MessagesPointAtTheStudentsLines) {
    const ShaderPair student{{"s.vert", "void main() { gl_Position = vec4(position, 1.0); }\n"},
                             {"s.frag", "varying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n"}};
    const ShaderPair compiled = apply_convention(Convention::three, student);
    EXPECT_EQ(detect_version(compiled.fragment.text).number, 300);
    EXPECT_GT(compiled.fragment.prelude_lines, 0);
    EXPECT_NE(compiled.fragment.text.find("#define gl_FragColor pc_fragColor"), std::string::npos);
    const int line = compiled.fragment.prelude_lines + 2;
    const auto d = parse_info_log("ERROR: s.frag:" + std::to_string(line) + ": 'x' : undeclared identifier\n",
                                  &compiled.fragment, "glslang");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, 2);
    EXPECT_EQ(d[0].file, "s.frag");
    EXPECT_EQ(d[0].quoted, "void main() { gl_FragColor = vec4(v, 1.0); }");
    EXPECT_EQ(apply_convention(Convention::three_raw, student).fragment.text, student.fragment.text);
}

}  // namespace
}  // namespace glint
