#include "reference/lighting_model.hpp"

#include <glm/geometric.hpp>

#include "reference/lighting_terms.hpp"

namespace glint {

EvaluationStage evaluation_stage(Task task) {
    switch (task) {
        case Task::gouraud: return EvaluationStage::per_vertex;
        case Task::flat: return EvaluationStage::per_face;
        default: return EvaluationStage::per_fragment;
    }
}

namespace {

bool uses_half_vector(Task task) { return task == Task::blinn_phong || task == Task::flat; }

// Task 1: colour = objectColor * I_d with k_d = 1.
glm::dvec3 lambert(const Scene& scene, const glm::dvec3& p, const glm::dvec3& n) {
    const glm::dvec3 l = light_vector(scene.light, p);
    return scene.material.object_color * diffuse_term(1.0, n, l);
}

// Tasks 2-5: (I_a + I_d) * objectColor * lightColor + I_s * lightColor.
glm::dvec3 phong_family(const Scene& scene, const ModelVariant& variant, const glm::dvec3& p, const glm::dvec3& n,
                        const glm::dvec3& camera) {
    const Material& m = scene.material;
    const glm::dvec3 light_color = scene.light.color.value_or(glm::dvec3(1.0));
    const glm::dvec3 l = light_vector(scene.light, p);
    const glm::dvec3 v = view_vector(camera, p);
    const double I_a = ambient_term(m.ka.value_or(0.0));
    const double I_d = diffuse_term(m.kd.value_or(0.0), n, l);
    const double s = m.shininess.value_or(1.0) * variant.exponent_factor;
    double I_s = uses_half_vector(scene.task) ? blinn_specular_term(m.ks.value_or(0.0), n, half_vector(l, v), s)
                                              : phong_specular_term(m.ks.value_or(0.0), reflection_vector(n, l), v, s);
    if (variant.gate_specular_by_diffuse && glm::dot(n, l) <= 0.0) I_s = 0.0;
    const glm::dvec3 specular_color = variant.specular_times_object_color ? m.object_color * light_color : light_color;
    return (I_a + I_d) * m.object_color * light_color + I_s * specular_color;
}

}  // namespace

glm::dvec3 shade(const Scene& scene, const ModelVariant& variant, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera) {
    if (scene.task == Task::lambert) return lambert(scene, p, n);
    return phong_family(scene, variant, p, n, camera);
}

}  // namespace glint
