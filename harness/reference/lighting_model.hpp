#pragma once
// Each task's lighting model as a composition of the terms in
// lighting_terms.hpp. A Formulation says which variant (or which mistake) to
// compose; the handout's reference is the default one. Templates over the
// scalar type, like the terms: double for the reference, float for the
// conditioning estimate.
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

// The colour at world position p with normal n (unit unless the formulation's
// mistake leaves it otherwise), seen from `camera`.
template <typename T>
Vec3<T> shade(const ModelInputs<T>& in, const Formulation& f, const Vec3<T>& p, const Vec3<T>& n, const Vec3<T>& camera);
glm::dvec3 shade(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera);

// l and v as the formulation writes them (reversed or unnormalised in some mistakes).
template <typename T>
Vec3<T> light_vector_as_written(const ModelInputs<T>& in, const Formulation& f, const Vec3<T>& p);
template <typename T>
Vec3<T> view_vector_as_written(const Formulation& f, const Vec3<T>& camera, const Vec3<T>& p);

}  // namespace glint
