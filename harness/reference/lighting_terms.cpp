#include "reference/lighting_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace glint {

template <typename T>
T clamped_dot(const Vec3<T>& a, const Vec3<T>& b) {
    return std::clamp(glm::dot(a, b), T(0), T(1));
}

template <typename T>
Vec3<T> glsl_normalize(const Vec3<T>& v) {
    const T length = glm::length(v);
    if (!(length > T(0))) {
        UndefinedScope::record(kNormalizeZero);
        return Vec3<T>(std::numeric_limits<T>::quiet_NaN());
    }
    return v / length;
}

template <typename T>
T glsl_pow(T x, T y) {
    if (x < T(0) || (x == T(0) && y <= T(0))) {
        UndefinedScope::record(kPowUndefined);
        return std::numeric_limits<T>::quiet_NaN();
    }
    return std::pow(x, y);
}

template <typename T>
Vec3<T> world_normal(const Mat3<T>& normal_matrix, const Vec3<T>& object_normal) {
    return normal_matrix * object_normal;
}

template <typename T>
Vec3<T> light_vector(LightType type, const Vec3<T>& light, const Vec3<T>& p) {
    return type == LightType::point ? glsl_normalize<T>(light - p) : glsl_normalize<T>(light);
}

glm::dvec3 light_vector(const Light& light, const glm::dvec3& p) {
    return light_vector<double>(light.type, light.type == LightType::point ? light.position : light.direction, p);
}

template <typename T>
Vec3<T> view_vector(const Vec3<T>& camera, const Vec3<T>& p) {
    return glsl_normalize<T>(camera - p);
}

template <typename T>
Vec3<T> reflection_vector(const Vec3<T>& n, const Vec3<T>& l) {
    return glsl_normalize<T>(T(2) * glm::dot(n, l) * n - l);
}

template <typename T>
Vec3<T> half_vector(const Vec3<T>& l, const Vec3<T>& v) {
    return glsl_normalize<T>(l + v);
}

template <typename T>
T ambient_term(T ka) {
    return ka;
}

template <typename T>
T diffuse_term(T kd, T n_dot_l) {
    return kd * n_dot_l;
}

template <typename T>
T phong_specular_term(T ks, T r_dot_v, T shininess) {
    return ks * glsl_pow(r_dot_v, shininess);
}

template <typename T>
T blinn_specular_term(T ks, T n_dot_h, T shininess) {
    return ks * glsl_pow(n_dot_h, shininess);
}

#define GLINT_INSTANTIATE_TERMS(T)                                                        \
    template T clamped_dot<T>(const Vec3<T>&, const Vec3<T>&);                            \
    template Vec3<T> glsl_normalize<T>(const Vec3<T>&);                                   \
    template T glsl_pow<T>(T, T);                                                         \
    template Vec3<T> world_normal<T>(const Mat3<T>&, const Vec3<T>&);                     \
    template Vec3<T> light_vector<T>(LightType, const Vec3<T>&, const Vec3<T>&);          \
    template Vec3<T> view_vector<T>(const Vec3<T>&, const Vec3<T>&);                      \
    template Vec3<T> reflection_vector<T>(const Vec3<T>&, const Vec3<T>&);                \
    template Vec3<T> half_vector<T>(const Vec3<T>&, const Vec3<T>&);                      \
    template T ambient_term<T>(T);                                                        \
    template T diffuse_term<T>(T, T);                                                     \
    template T phong_specular_term<T>(T, T, T);                                           \
    template T blinn_specular_term<T>(T, T, T);
GLINT_INSTANTIATE_TERMS(float)
GLINT_INSTANTIATE_TERMS(double)
#undef GLINT_INSTANTIATE_TERMS

}  // namespace glint
