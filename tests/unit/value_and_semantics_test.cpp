// shader/glsl_value.hpp (constants), scene/semantics.hpp (the semantic table) and
// scene/binding.hpp (resolving a reflected program's variables).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/binding.hpp"
#include "scene/semantics.hpp"
#include "shader/glsl_value.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

using Data = std::vector<double>;

TEST(ParseValue, Booleans) {
    auto t = parse_value("true", GlslType::bool_);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->type, GlslType::bool_);
    EXPECT_EQ(t->data, Data{1.0});
    auto f = parse_value("false", GlslType::bool_);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->data, Data{0.0});
}

TEST(ParseValue, Float) {
    auto v = parse_value("0.5", GlslType::float_);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->type, GlslType::float_);
    EXPECT_EQ(v->data, Data{0.5});
}

TEST(ParseValue, Vec3FromThreeNumbers) {
    auto v = parse_value("1,0.5,0", GlslType::vec3);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->type, GlslType::vec3);
    EXPECT_EQ(v->data, (Data{1.0, 0.5, 0.0}));
    auto spaced = parse_value(" 1, 0.5 ,0 ", GlslType::vec3);
    ASSERT_TRUE(spaced);
    EXPECT_EQ(spaced->data, (Data{1.0, 0.5, 0.0}));
}

TEST(ParseValue, OneNumberFillsAVector) {
    auto v = parse_value("2", GlslType::vec3);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->data, (Data{2.0, 2.0, 2.0}));
}

TEST(ParseValue, BadTextIsRejected) {
    EXPECT_FALSE(parse_value("abc", GlslType::float_));
    EXPECT_FALSE(parse_value("", GlslType::float_));
    EXPECT_FALSE(parse_value("0.5x", GlslType::float_));
    EXPECT_FALSE(parse_value("true", GlslType::float_));  // a float is not a bool
    EXPECT_FALSE(parse_value("1,,2", GlslType::vec3));
    EXPECT_FALSE(parse_value("1,2", GlslType::vec3));      // wrong count
    EXPECT_FALSE(parse_value("1,2,3,4", GlslType::vec3));  // wrong count
}

TEST(ParseValue, MatrixNeedsEveryEntry) {
    EXPECT_FALSE(parse_value("1", GlslType::mat3));  // no vec3(x)-style fill for matrices
    EXPECT_FALSE(parse_value("1,0,0,0,1,0,0,0", GlslType::mat3));
    auto m = parse_value("1,0,0,0,1,0,0,0,1", GlslType::mat3);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->type, GlslType::mat3);
    EXPECT_EQ(m->data, (Data{1, 0, 0, 0, 1, 0, 0, 0, 1}));
}

TEST(Semantics, FindIsCaseInsensitive) {
    const Semantic* s = find_semantic("model matrix");
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->name, "Model Matrix");
    EXPECT_EQ(s->kind, SemanticKind::uniform);
    EXPECT_EQ(s->type, GlslType::mat4);
    EXPECT_EQ(find_semantic("LIGHT COLOR"), find_semantic("Light Color"));
    EXPECT_EQ(find_semantic("Model Matrixx"), nullptr);
}

TEST(Semantics, DefaultNamesFollowTheContract) {
    const Semantic* m = default_semantic_for("mMatrix");
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->name, "Model Matrix");
    const Semantic* p = default_semantic_for("vertexPosition");
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->kind, SemanticKind::attribute);
    EXPECT_EQ(p->attribute, AttributeSemantic::position);
    EXPECT_EQ(default_semantic_for("foo"), nullptr);
}

TEST(Semantics, LightVectorsExistOnlyForTheirLightType) {
    Scene point;
    point.light.type = LightType::point;
    point.light.position = {1.0, 2.0, 3.0};
    const Semantic* dir = find_semantic("Light Direction");
    const Semantic* pos = find_semantic("Light Position");
    ASSERT_TRUE(dir && pos);
    EXPECT_FALSE(dir->evaluate(point));
    auto p = pos->evaluate(point);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->data, (Data{1.0, 2.0, 3.0}));

    Scene directional;
    directional.light.type = LightType::directional;
    directional.light.direction = {0.0, 0.0, 2.0};
    EXPECT_FALSE(pos->evaluate(directional));
    auto d = dir->evaluate(directional);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->data, (Data{0.0, 0.0, 2.0}));
}

TEST(Semantics, ModelMatrixIsColumnMajor) {
    Scene s;
    s.model.position = {4.0, 5.0, 6.0};
    auto v = find_semantic("Model Matrix")->evaluate(s);
    ASSERT_TRUE(v);
    ASSERT_EQ(v->data.size(), 16u);
    EXPECT_EQ(v->data[12], 4.0);  // translation is the fourth column
    EXPECT_EQ(v->data[13], 5.0);
    EXPECT_EQ(v->data[14], 6.0);
    EXPECT_EQ(v->data[3], 0.0);
}

ReflectedVariable var(std::string name, GlslType type) { return {std::move(name), type, 0, 1}; }

Reflection mmatrix_foo() {
    Reflection r;
    r.uniforms = {var("mMatrix", GlslType::mat4), var("foo", GlslType::vec3)};
    r.attributes = {var("vertexPosition", GlslType::vec3)};
    return r;
}

TEST(ResolveBinding, UnknownUniformNamesTheBindFlag) {
    try {
        resolve_binding(mmatrix_foo(), {});
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("foo"), std::string::npos) << what;
        EXPECT_NE(what.find("--bind foo="), std::string::npos) << what;
        EXPECT_EQ(what.find("mMatrix"), std::string::npos) << "mMatrix binds by default: " << what;
    }
}

TEST(ResolveBinding, OverrideBindsToASemantic) {
    const Binding b = resolve_binding(mmatrix_foo(), {{"foo", "Light Color"}});
    ASSERT_EQ(b.uniforms.size(), 2u);
    EXPECT_EQ(b.uniforms[0].name, "mMatrix");
    ASSERT_NE(b.uniforms[0].semantic, nullptr);
    EXPECT_EQ(b.uniforms[0].semantic->name, "Model Matrix");
    EXPECT_EQ(b.uniforms[1].name, "foo");
    ASSERT_NE(b.uniforms[1].semantic, nullptr);
    EXPECT_EQ(b.uniforms[1].semantic->name, "Light Color");
    EXPECT_FALSE(b.uniforms[1].constant);
    ASSERT_EQ(b.attributes.size(), 1u);
    EXPECT_EQ(b.attributes[0].semantic, AttributeSemantic::position);
    EXPECT_TRUE(b.binds("Light Color"));
    EXPECT_TRUE(b.needs(AttributeSemantic::position));
    EXPECT_FALSE(b.needs(AttributeSemantic::normal));
}

TEST(ResolveBinding, TypeMismatchThrows) {
    try {
        resolve_binding(mmatrix_foo(), {{"foo", "Model Matrix"}});
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("foo"), std::string::npos) << what;
        EXPECT_NE(what.find("mat4"), std::string::npos) << what;
    }
}

TEST(ResolveBinding, ConstantOverride) {
    const Binding b = resolve_binding(mmatrix_foo(), {{"foo", "1,0,0"}});
    ASSERT_EQ(b.uniforms.size(), 2u);
    const UniformBinding& foo = b.uniforms[1];
    EXPECT_EQ(foo.semantic, nullptr);
    ASSERT_TRUE(foo.constant);
    EXPECT_EQ(foo.constant->type, GlslType::vec3);
    EXPECT_EQ(foo.constant->data, (Data{1.0, 0.0, 0.0}));
}

TEST(ResolveBinding, NeitherSemanticNorConstantThrows) {
    EXPECT_THROW(resolve_binding(mmatrix_foo(), {{"foo", "bright red"}}), InputError);
}

LightSupport support_of(std::vector<std::string> uniforms) {
    Reflection r;
    for (auto& u : uniforms) r.uniforms.push_back(var(u, GlslType::vec3));
    return light_support(resolve_binding(r, {}));
}

TEST(LightSupportTest, DecidedByBoundLightSemantics) {
    EXPECT_EQ(support_of({"lightPosition"}), LightSupport::point);
    EXPECT_EQ(support_of({"lightDirection"}), LightSupport::directional);
    EXPECT_EQ(support_of({"lightPosition", "lightDirection"}), LightSupport::both);
    EXPECT_EQ(support_of({"objectColor"}), LightSupport::hard_coded);
}

TEST(LightSupportTest, Supports) {
    EXPECT_TRUE(supports(LightSupport::point, LightType::point));
    EXPECT_FALSE(supports(LightSupport::point, LightType::directional));
    EXPECT_TRUE(supports(LightSupport::directional, LightType::directional));
    EXPECT_FALSE(supports(LightSupport::directional, LightType::point));
    EXPECT_TRUE(supports(LightSupport::both, LightType::point));
    EXPECT_TRUE(supports(LightSupport::both, LightType::directional));
    EXPECT_TRUE(supports(LightSupport::hard_coded, LightType::directional));
}

TEST(EvaluateUniforms, ValuesOfTheScene) {
    Reflection r;
    r.uniforms = {var("objectColor", GlslType::vec3), var("lightDirection", GlslType::vec3), var("k", GlslType::float_)};
    const Binding b = resolve_binding(r, {{"k", "0.25"}});
    Scene s;  // point light: "Light Direction" is undefined and a shader taking both kinds gets zero
    s.material.object_color = {0.1, 0.2, 0.3};
    const auto values = evaluate_uniforms(b, s);
    ASSERT_EQ(values.size(), 3u);
    EXPECT_EQ(values[0].name, "objectColor");
    EXPECT_EQ(values[0].value.data, (Data{0.1, 0.2, 0.3}));
    EXPECT_EQ(values[1].value.data, (Data{0.0, 0.0, 0.0}));
    EXPECT_EQ(values[2].value.data, Data{0.25});
}

TEST(EvaluateUniforms, QuantityTheTaskLacksThrowsWhenABindNamesIt) {
    Reflection r;
    r.uniforms = {var("ks", GlslType::float_)};
    const Binding b = resolve_binding(r, {});
    Scene lambert;  // task lambert: material.ks is nullopt
    // Bound by the contract's name, it is 0, as ShaderLabWeb leaves it (issue 9).
    EXPECT_EQ(evaluate_uniforms(b, lambert)[0].value.data, Data{0.0});
    try {
        evaluate_uniforms(resolve_binding(r, {{"ks", "Specular"}}), lambert);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--bind ks="), std::string::npos) << e.what();
    }
    Scene phong;
    phong.task = Task::phong;
    phong.material.ks = 0.5;
    const auto values = evaluate_uniforms(b, phong);
    ASSERT_EQ(values.size(), 1u);
    EXPECT_EQ(values[0].value.data, Data{0.5});
}

}  // namespace
}  // namespace glint
