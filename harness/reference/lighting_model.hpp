#pragma once
// Each task's lighting model as a composition of the terms in
// lighting_terms.hpp. A Formulation says which variant (or which mistake) to
// compose; the handout's reference is the default one.
#include <glm/vec3.hpp>

#include "reference/formulation.hpp"
#include "scene/scene.hpp"

namespace glint {

// The colour at world position p with normal n (unit unless the formulation's
// mistake leaves it otherwise), seen from `camera`.
glm::dvec3 shade(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera);

// l and v as the formulation writes them (reversed or unnormalised in some mistakes).
glm::dvec3 light_vector_as_written(const Scene& scene, const Formulation& f, const glm::dvec3& p);
glm::dvec3 view_vector_as_written(const Formulation& f, const glm::dvec3& camera, const glm::dvec3& p);

}  // namespace glint
