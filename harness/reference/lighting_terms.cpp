#include "reference/lighting_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace glint {

double clamped_dot(const glm::dvec3& a, const glm::dvec3& b) { return std::clamp(glm::dot(a, b), 0.0, 1.0); }

glm::dvec3 world_normal(const glm::dmat3& normal_matrix, const glm::dvec3& object_normal) {
    return normal_matrix * object_normal;
}

glm::dvec3 light_vector(const Light& light, const glm::dvec3& p) {
    return light.type == LightType::point ? glm::normalize(light.position - p) : glm::normalize(light.direction);
}

glm::dvec3 view_vector(const glm::dvec3& camera, const glm::dvec3& p) { return glm::normalize(camera - p); }

glm::dvec3 reflection_vector(const glm::dvec3& n, const glm::dvec3& l) {
    return glm::normalize(2.0 * glm::dot(n, l) * n - l);
}

glm::dvec3 half_vector(const glm::dvec3& l, const glm::dvec3& v) { return glm::normalize(l + v); }

double ambient_term(double ka) { return ka; }

double diffuse_term(double kd, const glm::dvec3& n, const glm::dvec3& l) { return kd * clamped_dot(n, l); }

double phong_specular_term(double ks, const glm::dvec3& r, const glm::dvec3& v, double shininess) {
    return ks * std::pow(clamped_dot(r, v), shininess);
}

double blinn_specular_term(double ks, const glm::dvec3& n, const glm::dvec3& h, double shininess) {
    return ks * std::pow(clamped_dot(n, h), shininess);
}

}  // namespace glint

namespace glint {

double glsl_pow(double x, double y) {
    if (x < 0.0) return std::numeric_limits<double>::quiet_NaN();
    return std::pow(x, y);
}

}  // namespace glint
