// Issue 19 items 4-5 and issue 24 item 3: the n/a rule for light-type
// switches, the declared-but-inactive light inputs that n/a names, matrix and
// division expressions, scalar greys and the eye-space light semantics.
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "scene/bind_expression.hpp"
#include "scene/binding.hpp"
#include "scene/semantics.hpp"
#include "shader/convention.hpp"
#include "shader/declared_uniforms.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

using Data = std::vector<double>;

Scene point_scene() {
    Scene s;
    s.task = Task::phong;
    s.light.type = LightType::point;
    s.light.position = {1.0, 2.0, 3.0};
    s.light.color = glm::dvec3(1.0);
    s.material.ka = 0.1;
    s.material.kd = 0.7;
    s.material.ks = 0.3;
    s.material.shininess = 16.0;
    s.camera.position = {0.5, 1.0, 5.0};
    return s;
}

Scene directional_scene() {
    Scene s = point_scene();
    s.light.type = LightType::directional;
    s.light.direction = {0.0, 1.0, 1.0};
    return s;
}

ReflectedVariable var(std::string name, GlslType type) { return {std::move(name), type, 0, 1}; }

void expect_near(const Data& a, const Data& b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << i;
}

Data of(const glm::dvec4& v) { return {v.x, v.y, v.z, v.w}; }

std::string error_of(std::string_view text) {
    try {
        BindExpression::parse(text, "--bind x=" + std::string(text));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// --- the n/a rule --------------------------------------------------------

TEST(LightSwitch, OnlyOneVectorWithoutASwitchTakesOneKind) {
    Reflection r;
    r.uniforms = {var("lightDirection", GlslType::vec3)};
    const Binding b = resolve_binding(r, {});
    EXPECT_EQ(light_support(b), LightSupport::directional);
    EXPECT_FALSE(supports(light_support(b), LightType::point));
}

TEST(LightSwitch, AnActiveSwitchTakesBothKindsWhateverItBinds) {
    // The buggy shape: a directional vector, a switch, and a point branch
    // that uses something else (the camera). Every case must run.
    for (const char* name : {"directionalLight", "isDirectional", "uDirectional", "u_isDirectional"}) {
        Reflection r;
        r.uniforms = {var("lightDirection", GlslType::vec3), var(name, GlslType::bool_),
                      var("cameraPosition", GlslType::vec3)};
        const Binding b = resolve_binding(r, {});
        EXPECT_EQ(light_support(b), LightSupport::both) << name;
        EXPECT_TRUE(supports(light_support(b), LightType::point)) << name;
    }
    Reflection r;
    r.uniforms = {var("uPos", GlslType::vec3)};
    EXPECT_EQ(light_support(resolve_binding(r, {{"uPos", "Light Position"}})), LightSupport::point);
    r.uniforms.push_back(var("uKind", GlslType::int_));
    const Binding b = resolve_binding(r, {{"uPos", "Light Position"}, {"uKind", "Light Type"}});
    EXPECT_EQ(light_support(b), LightSupport::both);
    // A point case hands the directional branch's vector nothing: Light Type is 0, the position is the light's.
    const auto values = evaluate_uniforms(b, point_scene());
    ASSERT_EQ(values.size(), 2u);
    EXPECT_EQ(values[1].value.data, Data{0.0});
    EXPECT_EQ(evaluate_uniforms(b, directional_scene())[1].value.data, Data{1.0});
    EXPECT_EQ(evaluate_uniforms(b, directional_scene())[0].value.data, (Data{0.0, 0.0, 0.0}));
}

TEST(LightSwitch, AnIntNamedLightTypeIsNotGuessed) {
    // Courses disagree on which value means directional: it must be bound.
    Reflection r;
    r.uniforms = {var("lightType", GlslType::int_)};
    try {
        resolve_binding(r, {});
        FAIL() << "lightType bound by its name";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("\"Light Type\""), std::string::npos) << e.what();
    }
}

TEST(LightSwitch, PointLightAndLightTypeValues) {
    EXPECT_EQ(find_semantic("Point Light?")->evaluate(point_scene())->data, Data{1.0});
    EXPECT_EQ(find_semantic("Point Light?")->evaluate(directional_scene())->data, Data{0.0});
    EXPECT_EQ(evaluate_as(*find_semantic("Light Type"), GlslType::float_, directional_scene())->data, Data{1.0});
}

TEST(InactiveLightInputs, NamedForTheKindTheShaderCannotTake) {
    Reflection r;
    r.uniforms = {var("lightDirection", GlslType::vec3)};
    const std::vector<std::string> declared =
        declared_uniform_names("uniform vec3 lightPosition;\nuniform highp vec3 lightDirection, other[2];\n");
    EXPECT_EQ(declared, (std::vector<std::string>{"lightPosition", "lightDirection", "other"}));
    const Binding b = resolve_binding(r, {}, Convention::shaderlab, declared);
    EXPECT_EQ(light_support(b), LightSupport::directional);
    const std::string w = inactive_light_warning(b, LightType::point);
    EXPECT_NE(w.find("declares lightPosition but never reads it"), std::string::npos) << w;
    EXPECT_EQ(inactive_light_warning(b, LightType::directional), "");
    // No declaration, no warning: a shader that never mentions a point light.
    EXPECT_EQ(inactive_light_warning(resolve_binding(r, {}), LightType::point), "");
    // A --bind names the inactive input too.
    const Binding bound = resolve_binding(r, {{"uEye", "View Light Position"}}, Convention::shaderlab, {"uEye"});
    EXPECT_NE(inactive_light_warning(bound, LightType::point).find("uEye"), std::string::npos);
}

TEST(DeclaredUniforms, BlocksStructsDirectivesAndLocalsAreNotNames) {
    const auto names = declared_uniform_names(
        "#define uniform_thing 1\n"
        "uniform Material { vec3 kd; } mat;\n"
        "uniform struct L { vec3 p; } light;\n"
        "uniform Light lights[4];\n"
        "// uniform vec3 commented;\n"
        "void main() { vec3 local; }\n");
    EXPECT_EQ(names, (std::vector<std::string>{"light", "lights"}));
}

// --- expressions ---------------------------------------------------------

TEST(BindMatrixExpression, MatrixTimesPositionAndDirection) {
    const Scene s = point_scene();
    const glm::dmat4 v = s.view_matrix();
    const BindExpression p = BindExpression::parse("View Matrix*Light Position", "b");
    EXPECT_EQ(p.size(), 4);
    EXPECT_TRUE(p.transformed_point());
    expect_near(*p.evaluate(s), of(v * glm::dvec4(1.0, 2.0, 3.0, 1.0)));
    const Scene d = directional_scene();
    expect_near(*BindExpression::parse("View Matrix*Light Direction", "b").evaluate(d),
                of(v * glm::dvec4(0.0, 1.0, 1.0, 0.0)));
    // A vec3 uniform takes the product's xyz; the w = 1 of a point is what makes the translation count.
    Reflection r;
    r.uniforms = {var("uLightEye", GlslType::vec3), var("uLightEye4", GlslType::vec4)};
    const Binding b = resolve_binding(r, {{"uLightEye", "View Matrix*Light Position"},
                                          {"uLightEye4", "View Matrix*Light Position"}});
    const auto values = evaluate_uniforms(b, s);
    const glm::dvec4 eye = v * glm::dvec4(1.0, 2.0, 3.0, 1.0);
    expect_near(values[0].value.data, Data{eye.x, eye.y, eye.z});
    expect_near(values[1].value.data, of(eye));
    // The same as the semantic.
    expect_near(find_semantic("View Light Position")->evaluate(s)->data, Data{eye.x, eye.y, eye.z});
}

TEST(BindMatrixExpression, MatrixTimesMatrixIsAViewProjection) {
    const Scene s = point_scene();
    Reflection r;
    r.uniforms = {var("uViewProj", GlslType::mat4)};
    const Binding b = resolve_binding(r, {{"uViewProj", "Projection Matrix*View Matrix"}});
    const glm::dmat4 expected = s.projection_matrix() * s.view_matrix();
    const auto values = evaluate_uniforms(b, s);
    expect_near(values[0].value.data, Data(glm::value_ptr(expected), glm::value_ptr(expected) + 16));
    // Order matters: V * P is not P * V.
    const glm::dmat4 wrong = s.view_matrix() * s.projection_matrix();
    EXPECT_GT(std::abs(values[0].value.data[12] - glm::value_ptr(wrong)[12]) +
                  std::abs(values[0].value.data[14] - glm::value_ptr(wrong)[14]), 1e-6);
    // A mat4 product for a mat3 uniform, or a vec4 for a mat4, is an error.
    r.uniforms = {var("m", GlslType::mat3)};
    EXPECT_THROW(resolve_binding(r, {{"m", "Projection Matrix*View Matrix"}}), InputError);
}

TEST(BindMatrixExpression, ShapeErrorsShowWhere) {
    EXPECT_NE(error_of("Light Position*View Matrix").find("write the matrix first (it multiplies column vectors) (at column 16)"),
              std::string::npos) << error_of("Light Position*View Matrix");
    EXPECT_NE(error_of("Normal Matrix*Projection Matrix").find("a mat3 times a mat4"), std::string::npos);
    EXPECT_NE(error_of("View Matrix*Light Position.xyz").find("only a semantic's whole vec3"), std::string::npos);
    EXPECT_NE(error_of("View Matrix.x").find("is a matrix"), std::string::npos);
    EXPECT_NE(error_of("Object Color/Model Matrix").find("divided by a mat4"), std::string::npos);
    EXPECT_NE(error_of("Object Color/0").find("division by zero"), std::string::npos);
    EXPECT_NE(error_of("Object Color+1").find("expected '*', '/' or the end"), std::string::npos);
}

TEST(BindDivision, ByANumberAndReciprocals) {
    const Scene s = point_scene();
    EXPECT_EQ(*BindExpression::parse("Light Position/2", "b").evaluate(s), (Data{0.5, 1.0, 1.5}));
    EXPECT_EQ(*BindExpression::parse("1/Shininess", "b").evaluate(s), Data{1.0 / 16.0});
    EXPECT_EQ(*BindExpression::parse("Light Position/Light Position", "b").evaluate(s), (Data{1.0, 1.0, 1.0}));
    EXPECT_EQ(*BindExpression::parse("-2/Light Position.xy", "b").evaluate(s), (Data{-2.0, -1.0}));
    // Light Position/2 keeps a point's w.
    EXPECT_EQ(BindExpression::parse("Light Position/2", "b").vec4_w(), 1.0);
    // A division by a scene value of 0 is caught when the case is evaluated.
    Scene zero = s;
    zero.material.shininess = 0.0;
    Reflection r;
    r.uniforms = {var("inv", GlslType::float_)};
    EXPECT_THROW(evaluate_uniforms(resolve_binding(r, {{"inv", "1/Shininess"}}), zero), InputError);
}

TEST(ScalarGrey, AFloatSemanticFillsAVec3) {
    const Scene s = point_scene();
    Reflection r;
    r.uniforms = {var("material_specular", GlslType::vec3), var("ks", GlslType::vec3)};
    const Binding b = resolve_binding(r, {{"material_specular", "Specular"}});
    const auto values = evaluate_uniforms(b, s);
    EXPECT_EQ(values[0].value.data, (Data{0.3, 0.3, 0.3}));
    EXPECT_EQ(values[1].value.data, (Data{0.3, 0.3, 0.3}));  // bound by its name
    // An expression's float is not a grey: a vec3 bound to one is more likely the grader's slip.
    Reflection e;
    e.uniforms = {var("half", GlslType::vec3)};
    EXPECT_THROW(resolve_binding(e, {{"half", "Diffuse/2"}}), InputError);
    EXPECT_FALSE(provides(*find_semantic("Specular"), GlslType::vec2));
    EXPECT_FALSE(provides(*find_semantic("Canvas Height"), GlslType::vec3));  // not a colour's coefficient
}

TEST(EyeSpaceLight, EachCasesOwnLight) {
    const Scene s = directional_scene();
    const glm::dvec3 d = glm::dmat3(s.view_matrix()) * glm::dvec3(0.0, 1.0, 1.0);
    expect_near(find_semantic("View Light Direction")->evaluate(s)->data, Data{d.x, d.y, d.z});
    EXPECT_FALSE(find_semantic("View Light Position")->evaluate(s));
    EXPECT_FALSE(find_semantic("View Light Direction")->evaluate(point_scene()));
    Reflection r;
    r.uniforms = {var("uLightEye", GlslType::vec4)};
    const Binding b = resolve_binding(r, {{"uLightEye", "View Light Position"}});
    EXPECT_EQ(light_support(b), LightSupport::point);  // an eye-space point light, not a headlight
    EXPECT_EQ(evaluate_uniforms(b, point_scene())[0].value.data[3], 1.0);
}

TEST(LightPositionOrDirection, OneVec4WhoseWIsTheKind) {
    Reflection r;
    r.uniforms = {var("lightPos", GlslType::vec4), var("lightType", GlslType::int_)};
    const Binding b = resolve_binding(r, {{"lightPos", "Light Position or Direction"}, {"lightType", "Light Type"}});
    EXPECT_EQ(light_support(b), LightSupport::both);
    EXPECT_EQ(evaluate_uniforms(b, point_scene())[0].value.data, (Data{1.0, 2.0, 3.0, 1.0}));
    EXPECT_EQ(evaluate_uniforms(b, directional_scene())[0].value.data, (Data{0.0, 1.0, 1.0, 0.0}));
    EXPECT_EQ(evaluate_uniforms(b, directional_scene())[1].value.data, Data{1.0});
    // The vec4 alone (the shader reads its w) takes both kinds too.
    r.uniforms = {var("lightPos", GlslType::vec4)};
    EXPECT_EQ(light_support(resolve_binding(r, {{"lightPos", "Light Position or Direction"}})), LightSupport::both);
}

TEST(TextureSemantic, ASamplerTakesThisCasesColour) {
    Reflection r;
    r.uniforms = {var("albedo", GlslType::sampler2d), var("specMap", GlslType::sampler2d)};
    const Binding b = resolve_binding(r, {{"albedo", "Object Color"}, {"specMap", "Specular"}});
    ASSERT_EQ(b.textures.size(), 2u);
    EXPECT_TRUE(b.cannot_check_reason().empty());
    Scene s = point_scene();
    s.material.object_color = {0.25, 0.5, 0.75};
    const auto values = evaluate_uniforms(b, s);
    ASSERT_EQ(values.size(), 2u);
    EXPECT_TRUE(values[0].texel);
    EXPECT_EQ(values[0].value.data, (Data{0.25, 0.5, 0.75, 1.0}));
    EXPECT_EQ(values[1].value.data, (Data{0.3, 0.3, 0.3, 1.0}));
    // A position is not a colour; a scene without the quantity is the grader's error.
    EXPECT_THROW(resolve_binding(r, {{"albedo", "Light Position"}, {"specMap", "1,1,1"}}), InputError);
    Scene lambert = s;
    lambert.task = Task::lambert;
    lambert.material.ks.reset();
    EXPECT_THROW(evaluate_uniforms(b, lambert), InputError);
}

TEST(LightStruct, OneElementIsTheLightTheOthersAreOff) {
    Reflection r;
    r.uniforms = {var("lights[0].position", GlslType::vec3), var("lights[0].color", GlslType::vec3),
                  var("lights[0].enabled", GlslType::bool_), var("lights[1].position", GlslType::vec3),
                  var("lights[1].color", GlslType::vec3), var("lights[1].enabled", GlslType::bool_)};
    const Binding b = resolve_binding(r, {{"lights[0]", "Light"}});
    EXPECT_TRUE(b.warnings.empty());
    EXPECT_EQ(light_support(b), LightSupport::point);
    const auto values = evaluate_uniforms(b, point_scene());
    ASSERT_EQ(values.size(), 6u);
    EXPECT_EQ(values[0].value.data, (Data{1.0, 2.0, 3.0}));
    EXPECT_EQ(values[1].value.data, (Data{1.0, 1.0, 1.0}));
    EXPECT_EQ(values[2].value.data, Data{1.0});
    for (size_t i = 3; i < 6; ++i) EXPECT_EQ(values[i].value.data, Data(values[i].value.data.size(), 0.0)) << i;
    // A member the light has no name for says how to bind it; without the flag, the message suggests it.
    r.uniforms.push_back(var("lights[0].radius", GlslType::float_));
    try {
        resolve_binding(r, {{"lights[0]", "Light"}});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("member radius (float) has no light quantity"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(resolve_binding(r, {{"lights[0]", "Light"}, {"lights[0].radius", "10"}}));
    try {
        resolve_binding(r, {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--bind lights[0]=Light for all its members"), std::string::npos) << e.what();
    }
}

TEST(Glsl3Convention, VersionLineFirstAndHints) {
    const ShaderPair student{{"a.vert", "in vec3 position;\nvoid main() { gl_Position = vec4(position, 1.0); }\n", 0},
                             {"a.frag", "precision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", 0}};
    const ShaderPair compiled = apply_convention(Convention::three_glsl3, student);
    EXPECT_EQ(compiled.vertex.text.rfind("#version 300 es\nin vec3 position;", 0), 0u) << compiled.vertex.text;
    EXPECT_EQ(compiled.vertex.prelude_lines, 1);
    EXPECT_EQ(parse_convention("three-glsl3"), Convention::three_glsl3);
    const std::string hint = glsl3_hint(Convention::three_raw, student.vertex);
    EXPECT_NE(hint.find("--convention three-glsl3"), std::string::npos) << hint;
    EXPECT_EQ(hint.rfind("no #version line: ", 0), 0u) << hint;
    // GLSL ES 1.00 (attribute, varying) gets no hint, nor does a parameter's `in`, nor a shader with its version.
    EXPECT_EQ(glsl3_hint(Convention::three_raw, {"b.vert", "attribute vec3 p;\nvoid f(in vec3 x) {}\n", 0}), "");
    EXPECT_EQ(glsl3_hint(Convention::three_raw, {"c.vert", "#version 300 es\nin vec3 p;\n", 0}), "");
    EXPECT_EQ(glsl3_hint(Convention::shaderlab, student.vertex), "");
    EXPECT_NE(glsl3_hint(Convention::three_glsl3, {"d.vert", "#version 300 es\nin vec3 p;\n", 0}).find("remove the line"),
              std::string::npos);
}

}  // namespace
}  // namespace glint
