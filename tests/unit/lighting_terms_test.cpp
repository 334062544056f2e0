// reference/lighting_terms.hpp: each term of the handout's equations, checked
// against values worked out by hand.
#include "reference/lighting_terms.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace glint {
namespace {

using test::near3;
const double kS = 1.0 / std::sqrt(2.0);  // sin 45 = cos 45

TEST(ClampedDot, PositiveDotIsUnchanged) { EXPECT_DOUBLE_EQ(clamped_dot<double>({0.6, 0.8, 0.0}, {1.0, 0.0, 0.0}), 0.6); }

TEST(ClampedDot, NegativeDotClampsToZero) { EXPECT_EQ(clamped_dot<double>({0.6, 0.8, 0.0}, {-1.0, 0.0, 0.0}), 0.0); }

TEST(ClampedDot, DotAboveOneClampsToOne) { EXPECT_EQ(clamped_dot<double>({2.0, 0.0, 0.0}, {3.0, 0.0, 0.0}), 1.0); }

TEST(LightVector, PointLightPointsFromSurfaceToLight) {
    Light light;
    light.type = LightType::point;
    light.position = {1.0, 3.0, 4.0};
    // (1,3,4) - (1,0,0) = (0,3,4), length 5.
    EXPECT_TRUE(near3(light_vector(light, {1.0, 0.0, 0.0}), {0.0, 0.6, 0.8}));
}

TEST(LightVector, DirectionalLightIsNormalisedAndIndependentOfPosition) {
    Light light;
    light.type = LightType::directional;
    light.direction = {3.0, 0.0, 4.0};  // length 5, not unit
    light.position = {100.0, 100.0, 100.0};  // must be ignored
    EXPECT_TRUE(near3(light_vector(light, {0.0, 0.0, 0.0}), {0.6, 0.0, 0.8}));
    EXPECT_TRUE(near3(light_vector(light, {7.0, -2.0, 5.0}), {0.6, 0.0, 0.8}));
}

TEST(ViewVector, PointsFromSurfaceToCamera) {
    // (3,5,0) - (0,1,0) = (3,4,0), length 5.
    EXPECT_TRUE(near3(view_vector<double>({3.0, 5.0, 0.0}, {0.0, 1.0, 0.0}), {0.6, 0.8, 0.0}));
}

TEST(ReflectionVector, FortyFiveDegreesAboutY) {
    // n = (0,1,0), l = (s,s,0) with s = 1/sqrt2: 2<n,l>n - l = (0,2s,0) - (s,s,0) = (-s,s,0).
    EXPECT_TRUE(near3(reflection_vector<double>({0.0, 1.0, 0.0}, {kS, kS, 0.0}), {-kS, kS, 0.0}));
}

TEST(ReflectionVector, ResultIsNormalised) {
    // A non-unit l = (1,1,0): 2*1*(0,1,0) - (1,1,0) = (-1,1,0), normalised (-s,s,0).
    EXPECT_TRUE(near3(reflection_vector<double>({0.0, 1.0, 0.0}, {1.0, 1.0, 0.0}), {-kS, kS, 0.0}));
}

TEST(HalfVector, BisectsLightAndView) {
    EXPECT_TRUE(near3(half_vector<double>({1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}), {kS, kS, 0.0}));
    // l = (0,0.6,0.8), v = (0,0,1): l+v = (0,0.6,1.8), length sqrt(3.6).
    const double len = std::sqrt(3.6);
    EXPECT_TRUE(near3(half_vector<double>({0.0, 0.6, 0.8}, {0.0, 0.0, 1.0}), {0.0, 0.6 / len, 1.8 / len}));
}

TEST(AmbientTerm, IsKa) { EXPECT_EQ(ambient_term(0.15), 0.15); }

TEST(DiffuseTerm, IsKdTimesCosine) {
    // <(0,0,1), (0,0.6,0.8)> = 0.8; 0.8 * 0.8 = 0.64.
    EXPECT_NEAR(diffuse_term(0.8, clamped_dot<double>({0.0, 0.0, 1.0}, {0.0, 0.6, 0.8})), 0.64, 1e-15);
}

TEST(DiffuseTerm, LightBehindSurfaceGivesZero) {
    EXPECT_EQ(diffuse_term(0.8, clamped_dot<double>({0.0, 0.0, 1.0}, {0.0, 0.6, -0.8})), 0.0);
}

TEST(PhongSpecularTerm, CosineThirtyDegreesShininessEight) {
    // <r,v> = cos 30 = sqrt(3)/2; (sqrt(3)/2)^8 = (3/4)^4 = 81/256; ks 0.5 -> 81/512.
    const double c = std::cos(std::numbers::pi / 6.0), s = std::sin(std::numbers::pi / 6.0);
    EXPECT_NEAR(phong_specular_term(0.5, clamped_dot<double>({0.0, 0.0, 1.0}, {0.0, s, c}), 8.0), 81.0 / 512.0, 1e-14);
}

TEST(PhongSpecularTerm, NegativeDotGivesZero) {
    // <r,v> = -0.6: clamped to 0 before the power, so no highlight (and no NaN).
    EXPECT_EQ(phong_specular_term(0.5, clamped_dot<double>({0.0, 0.0, 1.0}, {0.0, 0.8, -0.6}), 8.0), 0.0);
}

TEST(BlinnSpecularTerm, CosineSixtyDegreesShininessEight) {
    // <n,h> = cos 60 = 0.5; 0.5^8 = 1/256; ks 0.75 -> 3/1024.
    const double c = 0.5, s = std::sqrt(3.0) / 2.0;
    EXPECT_NEAR(blinn_specular_term(0.75, clamped_dot<double>({0.0, 1.0, 0.0}, {s, c, 0.0}), 8.0), 3.0 / 1024.0, 1e-15);
}

TEST(BlinnSpecularTerm, NegativeDotGivesZero) {
    EXPECT_EQ(blinn_specular_term(0.75, clamped_dot<double>({0.0, 1.0, 0.0}, {0.0, -0.6, 0.8}), 3.0), 0.0);
}

TEST(GlslPow, NegativeBaseIsNaN) {
    // GLSL leaves pow(x, y) undefined for x < 0; glint models the drivers' NaN, even for integer y.
    EXPECT_TRUE(std::isnan(glsl_pow(-0.5, 2.0)));
    EXPECT_DOUBLE_EQ(glsl_pow(0.25, 0.5), 0.5);
    EXPECT_EQ(glsl_pow(0.0, 8.0), 0.0);
}

TEST(WorldNormal, NonUniformScaleUsesInverseTranspose) {
    // M = diag(2,1,1): (M^-1)^T = diag(0.5,1,1), so (1,1,0) -> (0.5,1,0), not renormalised.
    Scene scene;
    scene.model.scale = {2.0, 1.0, 1.0};
    const glm::dvec3 n = world_normal(scene.normal_matrix(), {1.0, 1.0, 0.0});
    EXPECT_TRUE(near3(n, {0.5, 1.0, 0.0}));
}

}  // namespace
}  // namespace glint
