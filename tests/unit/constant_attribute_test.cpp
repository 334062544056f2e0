// Issue 24 item 3: an attribute no ShaderLabWeb mesh provides (a course's
// `in vec3 aColor`) bound to a constant or a colour semantic, which every
// vertex reads as GL's generic attribute value.
#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/binding.hpp"
#include "scene/semantics.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

ReflectedVariable var(std::string name, GlslType type) { return {std::move(name), type, 0, 1}; }

Reflection with_colour(GlslType colour_type, const std::string& name = "aColor") {
    Reflection r;
    r.attributes = {var("vertexPosition", GlslType::vec3), var(name, colour_type)};
    return r;
}

const AttributeBinding& attribute(const Binding& b, const std::string& name) {
    for (const auto& a : b.attributes)
        if (a.name == name) return a;
    throw std::runtime_error("no attribute " + name);
}

std::string error_of(const Reflection& r, const BindOverrides& o) {
    try {
        resolve_binding(r, o);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

Scene scene_with(glm::dvec3 object_color) {
    Scene s;
    s.task = Task::lambert;
    s.material.object_color = object_color;
    return s;
}

TEST(ConstantAttribute, Vec3ConstantGetsWOne) {
    const Binding b = resolve_binding(with_colour(GlslType::vec3), {{"aColor", "1,0.5,0"}});
    const AttributeBinding& a = attribute(b, "aColor");
    EXPECT_EQ(a.semantic, AttributeSemantic::constant);
    EXPECT_EQ(a.colour, nullptr);
    const std::array<double, 4> want{1.0, 0.5, 0.0, 1.0};
    EXPECT_EQ(a.value, want);
    // Nothing per case: the constant itself.
    const std::vector<UniformValue> u = evaluate_uniforms(b, scene_with({0.2, 0.3, 0.4}));
    EXPECT_EQ(attribute_value(a, u), want);
    // The mesh arrays the shader needs are unchanged; the constant needs none.
    EXPECT_TRUE(b.needs(AttributeSemantic::position));
    EXPECT_FALSE(b.needs(AttributeSemantic::normal));
}

TEST(ConstantAttribute, FloatAndVec4Constants) {
    const Binding f = resolve_binding(with_colour(GlslType::float_, "aShade"), {{"aShade", "0.25"}});
    EXPECT_EQ(attribute(f, "aShade").value, (std::array<double, 4>{0.25, 0.0, 0.0, 1.0}));
    // A float attribute reads the first component of a colour.
    const Binding f3 = resolve_binding(with_colour(GlslType::float_, "aShade"), {{"aShade", "0.5,0.1,0.2"}});
    EXPECT_EQ(attribute(f3, "aShade").value[0], 0.5);
    const Binding v4 = resolve_binding(with_colour(GlslType::vec4, "vertexColor"), {{"vertexColor", "0.1,0.2,0.3,0.4"}});
    EXPECT_EQ(attribute(v4, "vertexColor").value, (std::array<double, 4>{0.1, 0.2, 0.3, 0.4}));
    const Binding v43 = resolve_binding(with_colour(GlslType::vec4, "vertexColor"), {{"vertexColor", "0.1,0.2,0.3"}});
    EXPECT_EQ(attribute(v43, "vertexColor").value, (std::array<double, 4>{0.1, 0.2, 0.3, 1.0}));
}

TEST(ConstantAttribute, SemanticColourIsEachCasesValue) {
    const Binding b = resolve_binding(with_colour(GlslType::vec3), {{"aColor", "Object Color"}});
    const AttributeBinding& a = attribute(b, "aColor");
    EXPECT_EQ(a.semantic, AttributeSemantic::constant);
    ASSERT_NE(a.colour, nullptr);
    EXPECT_EQ(a.colour->name, "Object Color");
    for (const glm::dvec3& c : {glm::dvec3(0.2, 0.3, 0.4), glm::dvec3(1.0, 0.0, 0.5)}) {
        const std::vector<UniformValue> u = evaluate_uniforms(b, scene_with(c));
        EXPECT_EQ(attribute_value(a, u), (std::array<double, 4>{c.x, c.y, c.z, 1.0}));
        // It is handed over as an attribute, never as a uniform.
        for (const auto& v : u)
            if (v.name == "aColor") {
                EXPECT_TRUE(v.attribute);
            }
    }
    // Case-insensitive, as every semantic name.
    EXPECT_NO_THROW(resolve_binding(with_colour(GlslType::vec3), {{"aColor", "object color"}}));
}

TEST(ConstantAttribute, UnknownSemanticIsAnError) {
    const std::string e = error_of(with_colour(GlslType::vec3), {{"aColor", "Objekt Color"}});
    EXPECT_NE(e.find("--bind aColor=Objekt Color"), std::string::npos) << e;
    EXPECT_NE(e.find("\"Object Color\""), std::string::npos) << e;  // names the colour semantics
}

TEST(ConstantAttribute, NonColourSemanticIsAnError) {
    const std::string e = error_of(with_colour(GlslType::vec3), {{"aColor", "Light Position"}});
    EXPECT_NE(e.find("\"Light Position\" is a vec3 uniform semantic"), std::string::npos) << e;
}

TEST(ConstantAttribute, IntAttributeIsAnError) {
    const std::string e = error_of(with_colour(GlslType::int_, "aId"), {{"aId", "1"}});
    EXPECT_NE(e.find("attribute aId is int"), std::string::npos) << e;
    EXPECT_NE(e.find("integer attribute"), std::string::npos) << e;
    EXPECT_NE(error_of(with_colour(GlslType::ivec3, "aId"), {{"aId", "Object Color"}}).find("integer attribute"),
              std::string::npos);
}

TEST(ConstantAttribute, MatrixAttributeIsAnError) {
    const std::string e = error_of(with_colour(GlslType::mat4, "aInstance"), {{"aInstance", "1,0,0,1"}});
    EXPECT_NE(e.find("attribute aInstance is mat4"), std::string::npos) << e;
    EXPECT_NE(e.find("matrix attribute"), std::string::npos) << e;
}

TEST(ConstantAttribute, TooFewComponentsIsAnError) {
    const std::string e = error_of(with_colour(GlslType::vec3), {{"aColor", "0.5"}});
    EXPECT_NE(e.find("attribute aColor is vec3 but the constant has 1 component"), std::string::npos) << e;
    EXPECT_NE(error_of(with_colour(GlslType::vec3), {{"aColor", "1,2,3,4,5"}}).find("1 to 4 numbers"),
              std::string::npos);
}

TEST(ConstantAttribute, UnboundAttributeSaysHowToBindIt) {
    const std::string e = error_of(with_colour(GlslType::vec3), {});
    EXPECT_NE(e.find("active attribute vec3 aColor has no binding"), std::string::npos) << e;
    EXPECT_NE(e.find("--bind aColor=R,G,B"), std::string::npos) << e;
}

TEST(ConstantAttribute, SemanticTheTaskLacksIsAnErrorPerCase) {
    const Binding b = resolve_binding(with_colour(GlslType::vec3), {{"aColor", "Specular"}});
    Scene s = scene_with({1.0, 1.0, 1.0});  // Lambert: no Specular
    EXPECT_THROW(evaluate_uniforms(b, s), InputError);
}

}  // namespace
}  // namespace glint
