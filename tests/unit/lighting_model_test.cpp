// reference/lighting_model.hpp: shade() for each task on a hand-built scene.
//
// Common geometry of the Phong-family tests: surface point p = 0 with normal
// n = (0,0,1), point light at (0,3,4) so l = (0,0.6,0.8) and <n,l> = 0.8,
// camera at (0,0,5) so v = (0,0,1).
//   Phong:  r = 2*0.8*n - l = (0,-0.6,0.8), <r,v> = 0.8.
//   Blinn:  h = (0,0.6,1.8)/sqrt(3.6), <n,h>^2 = 3.24/3.6 = 0.9.
// Material ka 0.1, kd 0.5, ks 0.5, shininess 2; object (1,0.5,0.25), light (0.8,1,0.6).
//   I_a + I_d = 0.1 + 0.5*0.8 = 0.5; objectColor*lightColor = (0.8,0.5,0.15).
#include "reference/lighting_model.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace glint {
namespace {

using test::near3;

const glm::dvec3 kOrigin{0.0};
const glm::dvec3 kUp{0.0, 0.0, 1.0};
const glm::dvec3 kCamera{0.0, 0.0, 5.0};

Scene lambert_scene() {
    Scene s;
    s.task = Task::lambert;
    s.material.object_color = {1.0, 0.5, 0.25};
    s.light.type = LightType::point;
    s.light.position = {0.0, 3.0, 4.0};
    return s;
}

Scene phong_family_scene(Task task) {
    Scene s;
    s.task = task;
    s.material.object_color = {1.0, 0.5, 0.25};
    s.material.ka = 0.1;
    s.material.kd = 0.5;
    s.material.ks = 0.5;
    s.material.shininess = 2.0;
    s.light.type = LightType::point;
    s.light.position = {0.0, 3.0, 4.0};
    s.light.color = glm::dvec3{0.8, 1.0, 0.6};
    return s;
}

TEST(ShadeLambert, ObjectColourTimesCosine) {
    // <n,l> = 0.8 -> (1,0.5,0.25) * 0.8.
    EXPECT_TRUE(near3(shade(lambert_scene(), {}, kOrigin, kUp, kCamera), {0.8, 0.4, 0.2}));
    // n = (0,1,0): <n,l> = 0.6.
    EXPECT_TRUE(near3(shade(lambert_scene(), {}, kOrigin, {0.0, 1.0, 0.0}, kCamera), {0.6, 0.3, 0.15}));
}

TEST(ShadeLambert, LightFromAPointOffTheOrigin) {
    // p = (0,3,0): l = (0,0,4)/4 = (0,0,1), <n,l> = 1.
    EXPECT_TRUE(near3(shade(lambert_scene(), {}, {0.0, 3.0, 0.0}, kUp, kCamera), {1.0, 0.5, 0.25}));
}

TEST(ShadeLambert, FacingAwayIsBlack) {
    // n = (0,-1,0): <n,l> = -0.6, clamped to 0.
    EXPECT_TRUE(near3(shade(lambert_scene(), {}, kOrigin, {0.0, -1.0, 0.0}, kCamera), {0.0, 0.0, 0.0}));
}

TEST(ShadePhong, AmbientDiffuseAndSpecular) {
    // I_s = 0.5 * 0.8^2 = 0.32: 0.5*(0.8,0.5,0.15) + 0.32*(0.8,1,0.6) = (0.656, 0.57, 0.267).
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::phong), {}, kOrigin, kUp, kCamera), {0.656, 0.57, 0.267}));
}

TEST(ShadePhong, GouraudUsesTheSameModel) {
    // Task 2 differs from task 3 in where the model is evaluated, not in the model.
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::gouraud), {}, kOrigin, kUp, kCamera), {0.656, 0.57, 0.267}));
}

TEST(ShadePhong, DirectionalLightWithNonUnitDirection) {
    Scene s = phong_family_scene(Task::phong);
    s.light.type = LightType::directional;
    s.light.direction = {0.0, 6.0, 8.0};  // normalises to the same l = (0,0.6,0.8)
    EXPECT_TRUE(near3(shade(s, {}, kOrigin, kUp, kCamera), {0.656, 0.57, 0.267}));
}

TEST(ShadePhong, ViewerOppositeTheReflectionHasNoHighlight) {
    // Camera at (0,3,-4): v = (0,0.6,-0.8), <r,v> = -0.36 - 0.64 = -1 -> I_s = 0.
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::phong), {}, kOrigin, kUp, {0.0, 3.0, -4.0}), {0.4, 0.25, 0.075}));
}

TEST(ShadePhong, MissingLightColourIsWhite) {
    Scene s = phong_family_scene(Task::phong);
    s.light.color.reset();
    // 0.5*(1,0.5,0.25) + 0.32*(1,1,1) = (0.82, 0.57, 0.445).
    EXPECT_TRUE(near3(shade(s, {}, kOrigin, kUp, kCamera), {0.82, 0.57, 0.445}));
}

TEST(ShadeBlinnPhong, HalfVectorHighlight) {
    // I_s = 0.5 * 0.9 = 0.45: (0.4,0.25,0.075) + 0.45*(0.8,1,0.6) = (0.76, 0.70, 0.345).
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::blinn_phong), {}, kOrigin, kUp, kCamera), {0.76, 0.70, 0.345}));
}

TEST(ShadeBlinnPhong, FlatUsesTheBlinnPhongModel) {
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::flat), {}, kOrigin, kUp, kCamera), {0.76, 0.70, 0.345}));
}

TEST(FormulationVariant, SpecularTimesObjectColour) {
    Formulation variant;
    variant.composition.specular_times_object_color = true;
    // Phong: (0.4,0.25,0.075) + 0.32*(0.8,0.5,0.15) = (0.656, 0.41, 0.123).
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::phong), variant, kOrigin, kUp, kCamera), {0.656, 0.41, 0.123}));
    // Blinn-Phong: (0.4,0.25,0.075) + 0.45*(0.8,0.5,0.15) = (0.76, 0.475, 0.1425).
    EXPECT_TRUE(
        near3(shade(phong_family_scene(Task::blinn_phong), variant, kOrigin, kUp, kCamera), {0.76, 0.475, 0.1425}));
}

TEST(FormulationVariant, ExponentFactorFour) {
    Formulation variant;
    variant.composition.exponent_factor = 4.0;  // s' = 8
    // Phong: 0.5 * 0.8^8 = 0.08388608 -> (0.4,0.25,0.075) + 0.08388608*(0.8,1,0.6).
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::phong), variant, kOrigin, kUp, kCamera),
                      {0.467108864, 0.33388608, 0.125331648}));
    // Blinn-Phong: 0.5 * 0.9^4 = 0.32805 -> (0.4,0.25,0.075) + 0.32805*(0.8,1,0.6).
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::blinn_phong), variant, kOrigin, kUp, kCamera),
                      {0.66244, 0.57805, 0.27183}));
}

TEST(FormulationVariant, GateSpecularByDiffusePhong) {
    // Light below the surface at (0,3,-4): l = (0,0.6,-0.8), <n,l> = -0.8, I_d = 0.
    // r = 2*(-0.8)*n - l = (0,-0.6,-0.8); camera at (0,-3,-4): v = r, <r,v> = 1, I_s = ks = 0.5.
    Scene s = phong_family_scene(Task::phong);
    s.light.position = {0.0, 3.0, -4.0};
    const glm::dvec3 camera{0.0, -3.0, -4.0};
    // Ungated: 0.1*(0.8,0.5,0.15) + 0.5*(0.8,1,0.6) = (0.48, 0.55, 0.315).
    EXPECT_TRUE(near3(shade(s, {}, kOrigin, kUp, camera), {0.48, 0.55, 0.315}));
    Formulation gated;
    gated.composition.gate_specular_by_diffuse = true;
    // Gated: the ambient term only.
    EXPECT_TRUE(near3(shade(s, gated, kOrigin, kUp, camera), {0.08, 0.05, 0.015}));
}

TEST(FormulationVariant, GateSpecularByDiffuseBlinnPhong) {
    // l = (0,0.6,-0.8), v = (0,0,1): h = (0,0.6,0.2)/sqrt(0.4), <n,h>^2 = 0.04/0.4 = 0.1; I_s = 0.05.
    Scene s = phong_family_scene(Task::blinn_phong);
    s.light.position = {0.0, 3.0, -4.0};
    // Ungated: 0.1*(0.8,0.5,0.15) + 0.05*(0.8,1,0.6) = (0.12, 0.10, 0.045).
    EXPECT_TRUE(near3(shade(s, {}, kOrigin, kUp, kCamera), {0.12, 0.10, 0.045}));
    Formulation gated;
    gated.composition.gate_specular_by_diffuse = true;
    EXPECT_TRUE(near3(shade(s, gated, kOrigin, kUp, kCamera), {0.08, 0.05, 0.015}));
}

TEST(FormulationVariant, GateLeavesLitSurfaceAlone) {
    Formulation gated;
    gated.composition.gate_specular_by_diffuse = true;
    EXPECT_TRUE(near3(shade(phong_family_scene(Task::phong), gated, kOrigin, kUp, kCamera), {0.656, 0.57, 0.267}));
}

// Mistakes in the composition, on the common geometry: I_a + I_d = 0.5, <r,v>^2 = 0.64.
Formulation composed(void (*tweak)(Composition&)) {
    Formulation f;
    tweak(f.composition);
    return f;
}

TEST(CompositionMistake, CoefficientsLeftOutOrInsideThePower) {
    const Scene s = phong_family_scene(Task::phong);
    // pow(ks <r,v>, s) = 0.4^2 = 0.16: (0.4,0.25,0.075) + 0.16*(0.8,1,0.6).
    EXPECT_TRUE(near3(shade(s, composed([](Composition& c) { c.ks_inside_pow = true; }), kOrigin, kUp, kCamera),
                      {0.528, 0.41, 0.171}));
    // I_s = 0.64: (0.4,0.25,0.075) + 0.64*(0.8,1,0.6).
    EXPECT_TRUE(near3(shade(s, composed([](Composition& c) { c.ks_omitted = true; }), kOrigin, kUp, kCamera),
                      {0.912, 0.89, 0.459}));
    // I_d = 0.8: 0.9*(0.8,0.5,0.15) + 0.32*(0.8,1,0.6).
    EXPECT_TRUE(near3(shade(s, composed([](Composition& c) { c.kd_omitted = true; }), kOrigin, kUp, kCamera),
                      {0.976, 0.77, 0.327}));
}

TEST(CompositionMistake, LightColourLeftOutOfTheAmbientOrAppliedTwice) {
    const Scene s = phong_family_scene(Task::phong);
    // 0.1*(1,0.5,0.25) + 0.4*(0.8,0.5,0.15) + 0.32*(0.8,1,0.6).
    EXPECT_TRUE(near3(shade(s, composed([](Composition& c) { c.ambient_without_light_color = true; }), kOrigin, kUp,
                            kCamera),
                      {0.676, 0.57, 0.277}));
    // 0.5*objectColor*lightColor^2 = 0.5*(0.64,0.5,0.09), plus the specular.
    EXPECT_TRUE(near3(shade(s, composed([](Composition& c) { c.light_color_twice = true; }), kOrigin, kUp, kCamera),
                      {0.576, 0.57, 0.237}));
}

TEST(CompositionMistake, DiffuseCosineAsWritten) {
    // Light below the surface: <n,l> = -0.8, <r,v> = -0.8 (no highlight).
    Scene s = phong_family_scene(Task::phong);
    s.light.position = {0.0, 3.0, -4.0};
    const auto with = [&](DiffuseCosine d) {
        Formulation f;
        f.composition.diffuse_cosine = d;
        return shade(s, f, kOrigin, kUp, kCamera);
    };
    EXPECT_TRUE(near3(with(DiffuseCosine::clamped), {0.08, 0.05, 0.015}));        // ambient only
    EXPECT_TRUE(near3(with(DiffuseCosine::unclamped), {-0.24, -0.15, -0.045}));   // (0.1 - 0.4)*(0.8,0.5,0.15)
    EXPECT_TRUE(near3(with(DiffuseCosine::absolute), {0.4, 0.25, 0.075}));        // (0.1 + 0.4)*...
    EXPECT_TRUE(near3(with(DiffuseCosine::half_lambert), {0.12, 0.075, 0.0225})); // (0.1 + 0.5*0.1)*...
}

TEST(FormulationVariant, VertexColourClampedBeforeInterpolation) {
    Scene s = phong_family_scene(Task::gouraud);
    s.material.ks = 2.0;  // I_s = 1.28: (0.4,0.25,0.075) + 1.28*(0.8,1,0.6) = (1.424, 1.53, 0.843)
    Formulation clamped;
    clamped.composition.colour_clamped = true;
    EXPECT_TRUE(near3(shade(s, {}, kOrigin, kUp, kCamera), {1.424, 1.53, 0.843}));
    EXPECT_TRUE(near3(shade(s, clamped, kOrigin, kUp, kCamera), {1.0, 1.0, 0.843}));
}

TEST(EvaluationStageTest, PerTask) {
    EXPECT_EQ(evaluation_stage(Task::lambert), EvaluationStage::per_fragment);
    EXPECT_EQ(evaluation_stage(Task::gouraud), EvaluationStage::per_vertex);
    EXPECT_EQ(evaluation_stage(Task::phong), EvaluationStage::per_fragment);
    EXPECT_EQ(evaluation_stage(Task::blinn_phong), EvaluationStage::per_fragment);
    EXPECT_EQ(evaluation_stage(Task::flat), EvaluationStage::per_face);
}

}  // namespace
}  // namespace glint
