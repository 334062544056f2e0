// diagnose/parameter_fit.hpp on images built on the CPU (no GL): the
// "student's" image is the reference of the same scene with another material,
// quantised as the canvas would show it, so the fit must recover that
// material; a plane under a directional light cannot tell k_d from ambient;
// the fit explains an image only below its thresholds.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <memory>

#include <gtest/gtest.h>

#include "diagnose/parameter_fit.hpp"
#include "mesh/procedural.hpp"
#include "reference/rasteriser.hpp"
#include "reference/reference_renderer.hpp"
#include "test_support.hpp"
#include "util/unorm8.hpp"

namespace glint {
namespace {

Scene phong_sphere() { return test::lit_sphere(Task::phong, 48, 24, 96, 96, {0.3, 0.4, 4.0}); }

// What the canvas shows of a correct shader for `s`: its exact image in RGBA8.
Rgba8Image shown_of(const Scene& s) {
    const DoubleImage exact = exact_image(render_reference(s));
    Rgba8Image out(exact.width, exact.height);
    for (size_t p = 0; p < exact.size(); ++p) {
        const glm::dvec4& c = exact.pixels[p];
        out.pixels[p] = {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b), 255};
    }
    return out;
}

ParameterFit fit(const Scene& case_scene, const Rgba8Image& shown, double closest_rmse = 1e9) {
    const std::optional<ParameterFit> f = fit_parameters(case_scene, render_reference(case_scene), shown, Tolerance{}, closest_rmse);
    if (!f) throw std::runtime_error("no fit: too few pixels");
    return *f;
}

TEST(ParameterFit, RecoversTheMaterialTheImageWasDrawnWith) {
    const Scene case_scene = phong_sphere();  // ka 0.1, kd 0.7, ks 0.5, shininess 20
    Scene student = case_scene;
    student.material.ka = 0.2;
    student.material.kd = 0.5;
    student.material.ks = 0.3;
    student.material.shininess = 40.0;
    const ParameterFit f = fit(case_scene, shown_of(student));
    const auto expect_fitted = [&](Parameter p, double truth, double expected) {
        const FittedParameter* fp = f.find(p);
        ASSERT_NE(fp, nullptr) << parameter_name(p);
        EXPECT_TRUE(fp->determined) << parameter_name(p);
        EXPECT_NEAR(fp->fitted, truth, 0.03 * truth) << parameter_name(p);
        EXPECT_DOUBLE_EQ(fp->expected, expected) << parameter_name(p);
    };
    expect_fitted(Parameter::ka, 0.2, 0.1);
    expect_fitted(Parameter::kd, 0.5, 0.7);
    expect_fitted(Parameter::ks, 0.3, 0.5);
    expect_fitted(Parameter::shininess, 40.0, 20.0);
    EXPECT_EQ(f.deviations, (std::vector<Deviation>{Deviation::ambient_scaled, Deviation::diffuse_scaled,
                                                    Deviation::specular_scaled, Deviation::shininess_off}));
    EXPECT_LT(f.specular_tint, 0.002);
    EXPECT_TRUE(f.explains);
}

TEST(ParameterFit, FindsTheCasesMaterialInACorrectImage) {
    const Scene case_scene = phong_sphere();
    const ParameterFit f = fit(case_scene, shown_of(case_scene));
    EXPECT_TRUE(f.deviations.empty());
    EXPECT_LT(f.rmse, 0.5);  // quantisation alone
    EXPECT_EQ(f.text(), "");
}

TEST(ParameterFit, AMissingAmbientTermIsNamed) {
    const Scene case_scene = phong_sphere();
    Scene student = case_scene;
    student.material.ka = 0.0;
    const ParameterFit f = fit(case_scene, shown_of(student));
    EXPECT_EQ(f.deviations, std::vector<Deviation>{Deviation::ambient_missing});
    EXPECT_NE(f.text().find("the ambient term is missing"), std::string::npos) << f.text();
}

// Lambert: the fit's only parameter is k_d, told apart from a constant term.
Scene lambert_plane() {
    Scene s;
    s.task = Task::lambert;
    s.mesh = std::make_shared<Mesh>(make_plane(4));
    s.width = 64;
    s.height = 64;
    s.camera.position = {0.0, 0.0, 3.0};
    s.light.type = LightType::directional;
    s.light.direction = {0.3, 0.4, 1.0};
    s.material.object_color = {0.9, 0.6, 0.3};
    return s;
}

TEST(ParameterFit, ATermThatIsConstantOverTheImageIsUndetermined) {
    // Under a directional light <n,l> is the same at every point of a plane:
    // k_d <n,l> is just another constant, indistinguishable from ambient.
    const Scene plane = lambert_plane();
    const ParameterFit on_plane = fit(plane, shown_of(plane));
    const FittedParameter* flat = on_plane.find(Parameter::kd);
    ASSERT_NE(flat, nullptr);
    EXPECT_FALSE(flat->determined);
    // A sphere under a point light shows <n,l> varying: k_d is determined.
    const Scene sphere = test::lit_sphere(Task::lambert, 48, 24, 96, 96, {0.3, 0.4, 4.0});
    const ParameterFit on_sphere = fit(sphere, shown_of(sphere));
    const FittedParameter* round = on_sphere.find(Parameter::kd);
    ASSERT_NE(round, nullptr);
    EXPECT_TRUE(round->determined);
    EXPECT_NEAR(round->fitted, 1.0, 0.02);
}

TEST(ParameterFit, ExplainsOnlyAtHalfTheClosestAcceptedRmse) {
    const Scene case_scene = phong_sphere();
    Scene student = case_scene;
    student.material.kd = 0.5;
    const Rgba8Image shown = shown_of(student);
    const double rmse = fit(case_scene, shown).rmse;
    ASSERT_GT(rmse, 0.0);
    EXPECT_TRUE(fit(case_scene, shown, 2.0 * rmse).explains);
    EXPECT_FALSE(fit(case_scene, shown, std::nextafter(2.0 * rmse, 0.0)).explains);
}

// Every `stride`-th fully covered pixel made 30 LSB brighter than the model
// allows (or saturated, which the fit leaves out).
Rgba8Image with_stray_pixels(Rgba8Image shown, const Scene& s, size_t stride) {
    const ReferenceImage ref = render_reference(s);
    size_t k = 0;
    for_each_full_pixel(*ref.raster, [&](int x, int y, size_t, uint32_t) {
        if (k++ % stride) return;
        Rgba8& px = shown.at(x, y);
        const auto brighter = [](uint8_t v) { return uint8_t(std::min(255, v + 30)); };
        px = {brighter(px.r), brighter(px.g), brighter(px.b), 255};
    });
    return shown;
}

TEST(ParameterFit, ExplainsOnlyWithAtMostOnePercentOfItsPixelsFailing) {
    const Scene case_scene = phong_sphere();
    Scene student = case_scene;
    student.material.kd = 0.5;
    const Rgba8Image shown = shown_of(student);
    const ParameterFit few = fit(case_scene, with_stray_pixels(shown, case_scene, 400));
    EXPECT_GT(few.failing_fraction, 0.0);
    EXPECT_LE(few.failing_fraction, 0.01);
    EXPECT_TRUE(few.explains);
    const ParameterFit many = fit(case_scene, with_stray_pixels(shown, case_scene, 50));
    EXPECT_GT(many.failing_fraction, 0.01);
    EXPECT_FALSE(many.explains);
}

// Issue 19: a shader writing alpha 0 shows a black image; with no channel off
// the clamp the fit has nothing to fit (residual 0, every term undetermined)
// and must not "explain" the image with the case's parameters.
TEST(ParameterFit, ABlackImageExplainsNothing) {
    const Scene case_scene = phong_sphere();
    Rgba8Image black = shown_of(case_scene);
    for (auto& p : black.pixels) p = {0, 0, 0, 255};
    const ParameterFit f = fit(case_scene, black);
    EXPECT_FALSE(f.explains);
    EXPECT_TRUE(std::none_of(f.parameters.begin(), f.parameters.end(),
                             [](const FittedParameter& p) { return p.determined; }));
}

}  // namespace
}  // namespace glint
