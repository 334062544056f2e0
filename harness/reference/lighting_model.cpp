#include "reference/lighting_model.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "reference/lighting_terms.hpp"

namespace glint {
namespace {

bool uses_half_vector(Task task) { return task == Task::blinn_phong || task == Task::flat; }

// Task 1: colour = objectColor * I_d with k_d = 1.
glm::dvec3 lambert(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n) {
    const glm::dvec3 l = light_vector_as_written(scene, f, p);
    return scene.material.object_color * diffuse_term(1.0, n, l);
}

// I_s with the formulation's choices: Phong's <r,v> or Blinn-Phong's <n,h>.
double specular(const Scene& scene, const Formulation& f, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v) {
    const Material& m = scene.material;
    const double ks = m.ks.value_or(0.0);
    const double s = m.shininess.value_or(1.0) * f.exponent_factor;
    const bool blinn = uses_half_vector(scene.task) != f.phong_blinn_swapped;
    if (f.gate_specular_by_diffuse && glm::dot(n, l) <= 0.0) return 0.0;
    if (blinn) {
        const glm::dvec3 h = half_vector(l, v);
        if (f.unclamped_pow_base) return ks * glsl_pow(glm::dot(n, h), s);
        return blinn_specular_term(ks, n, h, s);
    }
    glm::dvec3 r = reflection_vector(n, l);
    if (f.reflect_wrong_sign) r = -r;
    if (f.unclamped_pow_base) return ks * glsl_pow(glm::dot(r, v), s);
    return phong_specular_term(ks, r, v, s);
}

// Tasks 2-5: (I_a + I_d) * objectColor * lightColor + I_s * lightColor.
glm::dvec3 phong_family(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                        const glm::dvec3& camera) {
    const Material& m = scene.material;
    const glm::dvec3 light_color = f.light_color_ignored ? glm::dvec3(1.0) : scene.light.color.value_or(glm::dvec3(1.0));
    const glm::dvec3 l = light_vector_as_written(scene, f, p);
    const glm::dvec3 v = view_vector_as_written(f, camera, p);
    const double I_a = ambient_term(m.ka.value_or(0.0));
    const double I_d = diffuse_term(m.kd.value_or(0.0), n, l);
    const double I_s = specular(scene, f, n, l, v);
    const glm::dvec3 surface = m.object_color * light_color;
    const glm::dvec3 ambient = f.ambient_without_object_color ? I_a * light_color : I_a * surface;
    const glm::dvec3 specular_color = f.specular_times_object_color ? surface : light_color;
    return ambient + I_d * surface + I_s * specular_color;
}

}  // namespace

glm::dvec3 light_vector_as_written(const Scene& scene, const Formulation& f, const glm::dvec3& p) {
    if (!f.light_reversed && f.light_normalised) return light_vector(scene.light, p);
    glm::dvec3 l = scene.light.type == LightType::point ? scene.light.position - p : scene.light.direction;
    if (f.light_reversed) l = -l;
    return f.light_normalised ? glm::normalize(l) : l;
}

glm::dvec3 view_vector_as_written(const Formulation& f, const glm::dvec3& camera, const glm::dvec3& p) {
    if (!f.view_reversed && f.view_normalised) return view_vector(camera, p);
    glm::dvec3 v = camera - p;
    if (f.view_reversed) v = -v;
    return f.view_normalised ? glm::normalize(v) : v;
}

glm::dvec3 shade(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera) {
    if (scene.task == Task::lambert) return lambert(scene, f, p, n);
    return phong_family(scene, f, p, n, camera);
}

}  // namespace glint
