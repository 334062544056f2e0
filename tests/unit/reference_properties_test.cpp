// Property tests (rapidcheck) of the CPU reference checking itself: each term
// stays within its bounds; the image is invariant under a rigid motion of the
// whole scene; the colour is continuous in the light position away from the
// points where GLSL leaves it undefined.
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "mesh/procedural.hpp"
#include "reference/lighting_model.hpp"
#include "reference/lighting_terms.hpp"
#include "reference/reference_renderer.hpp"
#include "test_support.hpp"

namespace glint {
namespace {

// A unit vector from three generated numbers (rejecting the near-zero ones).
glm::dvec3 unit(double x, double y, double z) {
    glm::dvec3 v(x, y, z);
    RC_PRE(glm::length(v) > 1e-3);
    return glm::normalize(v);
}
rc::Gen<double> in_range(double lo, double hi) {
    return rc::gen::map(rc::gen::inRange(0, 1000001), [lo, hi](int i) { return lo + (hi - lo) * i / 1e6; });
}

RC_GTEST_PROP(TermBounds, EachTermStaysWithinItsBounds, ()) {
    const auto c = [] { return *in_range(-1.0, 1.0); };
    const glm::dvec3 n = unit(c(), c(), c()), l = unit(c(), c(), c()), v = unit(c(), c(), c());
    const double kd = *in_range(0.0, 1.0), ks = *in_range(0.0, 1.0), s = *in_range(1.0, 10000.0);
    const double d = clamped_dot<double>(n, l);
    RC_ASSERT(d >= 0.0 && d <= 1.0);
    const double I_d = diffuse_term(kd, clamped_dot(n, l));
    RC_ASSERT(I_d >= 0.0 && I_d <= kd);
    const double I_phong = phong_specular_term(ks, clamped_dot(reflection_vector(n, l), v), s);
    RC_ASSERT(I_phong >= 0.0 && I_phong <= ks);
    const glm::dvec3 sum = l + v;
    RC_PRE(glm::length(sum) > 1e-6);  // h is undefined for l = -v
    const double I_blinn = blinn_specular_term(ks, clamped_dot(n, half_vector(l, v)), s);
    RC_ASSERT(I_blinn >= 0.0 && I_blinn <= ks);
    RC_ASSERT(ambient_term(kd) == kd);
    RC_ASSERT(std::abs(glm::length(reflection_vector(n, l)) - 1.0) < 1e-12);
}

Scene small_scene(Task task) { return test::lit_sphere(task, 16, 8, 32, 32, {0.3, 0.4, 4.0}); }

// ShaderLabWeb's lookAt fixes up = (0,1,0), so the motions that leave the
// image unchanged are rotations about the vertical axis and translations.
RC_GTEST_PROP(RigidMotion, ImageIsInvariantUnderAMotionOfTheWholeScene, ()) {
    const Task task = *rc::gen::element(Task::lambert, Task::gouraud, Task::phong, Task::blinn_phong, Task::flat);
    const double angle = *in_range(-180.0, 180.0);
    const glm::dvec3 t(*in_range(-5.0, 5.0), *in_range(-5.0, 5.0), *in_range(-5.0, 5.0));
    const Scene a = small_scene(task);
    Scene b = a;
    const glm::dmat4 motion = glm::rotate(glm::translate(glm::dmat4(1.0), t), glm::radians(angle), glm::dvec3(0, 1, 0));
    const auto move = [&](const glm::dvec3& p) { return glm::dvec3(motion * glm::dvec4(p, 1.0)); };
    b.model.position = move(a.model.position);
    b.model.rotation_axis = {0.0, 1.0, 0.0};
    b.model.rotation_angle_deg = angle;
    b.camera.position = move(a.camera.position);
    b.camera.target = move(a.camera.target);
    b.light.position = move(a.light.position);

    const ReferenceImage ra = render_reference(a), rb = render_reference(b);
    const Conditioning ca = estimate_conditioning(a, ra, Formulation{});
    const DoubleImage ea = exact_image(ra), eb = exact_image(rb);
    size_t compared = 0;
    for (size_t p = 0; p < ea.size(); ++p) {
        if (ra.raster->coverage.pixels[p] != Coverage::full || rb.raster->coverage.pixels[p] != Coverage::full) continue;
        // The two sides of a full pixel are the same surface point up to rounding:
        // within the estimated fp32 spread plus a hair for fp64's own rounding.
        const double allowed = (ca.spread[ra.raster->first[p]] + 1e-3) / 255.0;
        for (int c = 0; c < 3; ++c) RC_ASSERT(std::abs(ea.pixels[p][c] - eb.pixels[p][c]) <= allowed);
        ++compared;
    }
    RC_ASSERT(compared > 100u);  // the sphere covers a good part of the image
}

RC_GTEST_PROP(Continuity, ColourIsContinuousInTheLightPosition, ()) {
    const Task task = *rc::gen::element(Task::lambert, Task::phong, Task::blinn_phong);
    Scene s = small_scene(task);
    const auto c = [] { return *in_range(-1.0, 1.0); };
    const glm::dvec3 n = unit(c(), c(), c());
    const glm::dvec3 p(0.0), camera = 4.0 * unit(c(), c(), c());
    s.light.position = glm::dvec3(*in_range(-5.0, 5.0), *in_range(-5.0, 5.0), *in_range(-5.0, 5.0));
    RC_PRE(glm::length(s.light.position - p) > 0.1);  // not at the surface point itself
    const glm::dvec3 l = glm::normalize(s.light.position - p), v = glm::normalize(camera - p);
    RC_PRE(glm::length(l + v) > 1e-3);                  // h defined
    const glm::dvec3 before = shade(s, Formulation{}, p, n, camera);
    s.light.position += 1e-7 * unit(c(), c(), c());
    const glm::dvec3 after = shade(s, Formulation{}, p, n, camera);
    // |d colour / d light| is bounded by (1 + shininess) / distance away from the undefined points.
    for (int i = 0; i < 3; ++i) RC_ASSERT(std::abs(after[i] - before[i]) <= 1e-7 * (1.0 + 20.0) / 0.1 * 4.0);
}

}  // namespace
}  // namespace glint
