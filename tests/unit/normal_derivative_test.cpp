// The flat task's mistake face-normal-from-normal-derivatives,
// cross(dFdx(vNormal), dFdy(vNormal)) (reference/shading_samples.cpp): its
// image on the three kinds of surface the argument predicts. On a sphere the
// vertex normals are p / r, so their derivatives are the position's over r and
// the image is the reference's; under a non-uniform scale it is not; on a
// plane the normals do not vary, fp32 rounding decides every pixel, and the
// mistake predicts none of them (kRoundingDecides) rather than something wrong.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "reference/formulation.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/undefined_ops.hpp"
#include "test_support.hpp"

namespace glint {
namespace {

Formulation normal_derivatives(bool normalised) {
    for (const Formulation& f : mistake_catalogue(Task::flat))
        if (f.name == "face-normal-from-normal-derivatives" && f.geometry.normal_normalised_per_vertex == normalised)
            return f;
    ADD_FAILURE() << "no face-normal-from-normal-derivatives in flat's catalogue";
    return {};
}

struct Figures {
    size_t candidates = 0, unpredicted = 0, differing = 0;  // differing: by more than 0.5 LSB
};

Figures against_reference(const Scene& scene, const Formulation& f) {
    const auto raster = rasterise_scene(scene, 1.0 / 16.0);
    const ReferenceImage ref = shade_reference(scene, raster, Formulation{});
    const ReferenceImage mistake = shade_reference(scene, raster, f);
    Figures out;
    out.candidates = ref.candidate_colour.size();
    for (size_t c = 0; c < out.candidates; ++c) {
        if (mistake.candidate_undefined[c] & kRoundingDecides) {
            ++out.unpredicted;
            continue;
        }
        const glm::dvec3 d =
            glm::abs(glm::clamp(mistake.candidate_colour[c], 0.0, 1.0) - glm::clamp(ref.candidate_colour[c], 0.0, 1.0));
        if (std::max({d.x, d.y, d.z}) * 255.0 > 0.5) ++out.differing;
    }
    return out;
}

TEST(NormalDerivative, OnASphereItIsTheReference) {
    for (const bool normalised : {false, true}) {
        SCOPED_TRACE(normalised ? "normalised per vertex" : "as transformed");
        Scene scene = test::lit_sphere(Task::flat, 24, 12, 96, 96, {0.4, 0.7, 3.2});
        scene.model.rotation_axis = {0.0, 1.0, 0.0};
        scene.model.rotation_angle_deg = 35.0;
        scene.model.scale = glm::dvec3(1.3);  // uniform: M^-T n stays radial
        const Figures f = against_reference(scene, normal_derivatives(normalised));
        ASSERT_GT(f.candidates, 2000u);
        EXPECT_EQ(f.unpredicted, 0u);
        EXPECT_EQ(f.differing, 0u);
    }
}

TEST(NormalDerivative, UnderANonUniformScaleItIsNot) {
    Scene scene = test::lit_sphere(Task::flat, 24, 12, 96, 96, {0.4, 0.7, 3.2});
    scene.model.scale = {1.7, 0.7, 1.1};
    for (const bool normalised : {false, true}) {
        SCOPED_TRACE(normalised ? "normalised per vertex" : "as transformed");
        const Figures f = against_reference(scene, normal_derivatives(normalised));
        EXPECT_LT(f.unpredicted, f.candidates / 10);
        EXPECT_GT(f.differing, f.candidates / 20);
    }
    // The two ways of passing the normal differ there too: both are in the catalogue for it.
    const auto raster = rasterise_scene(scene, 1.0 / 16.0);
    const ReferenceImage a = shade_reference(scene, raster, normal_derivatives(false));
    const ReferenceImage b = shade_reference(scene, raster, normal_derivatives(true));
    size_t apart = 0;
    for (size_t c = 0; c < a.candidate_colour.size(); ++c)
        apart += glm::length(a.candidate_colour[c] - b.candidate_colour[c]) * 255.0 > 1.0;
    EXPECT_GT(apart, a.candidate_colour.size() / 20);
}

TEST(NormalDerivative, WhereTheNormalsDoNotVaryItPredictsNothing) {
    Scene scene = test::lit_sphere(Task::flat, 4, 4, 64, 64, {0.5, 2.0, 2.5});
    scene.mesh = std::make_shared<Mesh>(make_plane(4));
    const Figures f = against_reference(scene, normal_derivatives(true));
    ASSERT_GT(f.candidates, 500u);
    EXPECT_EQ(f.unpredicted, f.candidates);
}

TEST(NormalDerivative, TheReferenceNeverMeetsRoundingDecides) {
    Scene scene = test::lit_sphere(Task::flat, 4, 4, 64, 64, {0.5, 2.0, 2.5});
    scene.mesh = std::make_shared<Mesh>(make_plane(4));
    const auto raster = rasterise_scene(scene, 1.0 / 16.0);
    for (const Formulation& f : accepted_formulations(Task::flat)) {
        const ReferenceImage ref = shade_reference(scene, raster, f);
        EXPECT_TRUE(std::none_of(ref.candidate_undefined.begin(), ref.candidate_undefined.end(), [](uint8_t u) {
            return (u & kRoundingDecides) != 0;
        })) << f.name;
    }
}

}  // namespace
}  // namespace glint
