#pragma once
// Each task's lighting model as a composition of the terms in lighting_terms.hpp,
// plus the stage where it is evaluated (per vertex, per fragment, per face).
#include <string>

#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace glint {

// Choices the handout leaves open. The reference is the default-constructed one.
struct ModelVariant {
    std::string name = "reference";
    bool specular_times_object_color = false;  // "I_s is sometimes only multiplied with the light color"
    double exponent_factor = 1.0;              // Blinn-Phong's s' = 4s heuristic
    bool gate_specular_by_diffuse = false;     // no highlight where <n,l> <= 0
};

enum class EvaluationStage { per_vertex, per_fragment, per_face };
EvaluationStage evaluation_stage(Task task);

// The colour at world position p with unit normal n, seen from `camera`.
glm::dvec3 shade(const Scene& scene, const ModelVariant& variant, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera);

}  // namespace glint
