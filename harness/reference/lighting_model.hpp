#pragma once
// Each task's lighting model as a composition of the terms in
// lighting_terms.hpp, in two steps that mirror the two halves of a
// Formulation: the geometry gives, at one point, the cosines <n,l> and <r,v>
// (or <n,h>) as the shader writes them (`term_sample`); the composition weighs
// the terms I_a, I_d, I_s by the material and combines them into a colour
// (`compose`). Templates over the scalar type: double for the reference,
// float for the conditioning estimate.
#include "reference/formulation.hpp"
#include "reference/lighting_terms.hpp"
#include "scene/scene.hpp"

namespace glint {

// The scene's light and material as the shader receives them.
template <typename T>
struct ModelInputs {
    Task task = Task::lambert;
    LightType light_type = LightType::point;
    Vec3<T> light{0};         // point light position, or direction towards a directional light
    Vec3<T> light_color{1};
    Vec3<T> object_color{1};
    T ka = 0, kd = 0, ks = 0, shininess = 1;
};

template <typename T>
ModelInputs<T> model_inputs(const Scene& scene);

// The two cosines the lighting equation needs at one point, before any clamp.
template <typename T>
struct TermSample {
    T n_dot_l = 0;       // <n, l>
    T specular_dot = 0;  // <r, v> (Phong) or <n, h> (Blinn-Phong); 0 for Lambert
};

// Where the shader believes things are at one point: the position it uses for
// l and the one it uses for v (they differ in some mistakes), the normal
// (unit unless the formulation's mistake leaves it otherwise) and the camera.
template <typename T>
struct SurfacePoint {
    Vec3<T> light_from;  // position l is measured from
    Vec3<T> view_from;   // position v is measured from
    Vec3<T> normal;
    Vec3<T> camera;
};

template <typename T>
TermSample<T> term_sample(const ModelInputs<T>& in, const Geometry& g, const SurfacePoint<T>& at);

// The colour of one sample under a composition: Lambert's objectColor * I_d, or
// (I_a + I_d) * objectColor * lightColor + I_s * lightColor for tasks 2-5.
template <typename T>
Vec3<T> compose(const ModelInputs<T>& in, const Composition& c, const TermSample<T>& s);

// Both steps at once, at world position p with normal n seen from `camera`.
glm::dvec3 shade(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera);

// l and v as the geometry writes them (reversed or unnormalised in some mistakes).
template <typename T>
Vec3<T> light_vector_as_written(const ModelInputs<T>& in, const Geometry& g, const Vec3<T>& p);
template <typename T>
Vec3<T> view_vector_as_written(const Geometry& g, const Vec3<T>& camera, const Vec3<T>& p);

}  // namespace glint
