#pragma once
// The handout's lighting equations, one small function per term. Each is a
// template over the scalar type: the reference evaluates them in double, and
// the conditioning estimate evaluates the same code in float, as a shader would.
// Defined here, inline: they run once per candidate of every formulation judged.
// The reference clamps every dot product to [0, 1], as the handout's hint says.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "reference/undefined_ops.hpp"
#include "scene/scene.hpp"

namespace glint {

template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <typename T>
using Mat3 = glm::mat<3, 3, T, glm::defaultp>;

template <typename T>
T clamped_dot(const Vec3<T>& a, const Vec3<T>& b) {
    return std::clamp(glm::dot(a, b), T(0), T(1));
}

// normalize() of a zero vector, out of line: the caller's fast path stays small enough to inline.
template <typename T>
[[gnu::noinline, gnu::cold]] Vec3<T> undefined_normalize() {
    UndefinedScope::record(kNormalizeZero);
    return Vec3<T>(std::numeric_limits<T>::quiet_NaN());
}

// GLSL's normalize: undefined for a zero vector (recorded), NaN as drivers give it.
// Always inlined: a few normalisations per sample of every formulation judged,
// and as a call it was a sixth of the reference's time (docs/performance.md).
// Inlining moves no result: the build's x86-64 baseline has no FMA to contract into.
template <typename T>
[[gnu::always_inline]] inline Vec3<T> glsl_normalize(const Vec3<T>& v) {
    const T length = glm::length(v);
    if (!(length > T(0))) [[unlikely]]
        return undefined_normalize<T>();
    // The fp64 reference multiplies by the reciprocal: one division, not three,
    // for a last-bit difference (about 1e-13 LSB). fp32 divides, as written.
    if constexpr (std::is_same_v<T, double>)
        if (length > 1e-300) return v * (1.0 / length);
    return v / length;
}

// GLSL's pow(x, y): undefined for x < 0, or x = 0 with y <= 0 (recorded); NaN
// there, as exp2(y * log2(x)) gives on the drivers glint knows. C's pow would
// give a real answer for integer y.
template <typename T>
T glsl_pow(T x, T y) {
    if (x < T(0) || (x == T(0) && y <= T(0))) {
        UndefinedScope::record(kPowUndefined);
        return std::numeric_limits<T>::quiet_NaN();
    }
    return std::pow(x, y);
}

// Object-space normal to world space with (M^-1)^T; not renormalised here.
template <typename T>
Vec3<T> world_normal(const Mat3<T>& normal_matrix, const Vec3<T>& object_normal) {
    return normal_matrix * object_normal;
}

// l: unit vector from the surface point towards the light. `light` is the
// position of a point light or the direction (towards the light) of a directional one.
template <typename T>
Vec3<T> light_vector(LightType type, const Vec3<T>& light, const Vec3<T>& p) {
    return type == LightType::point ? glsl_normalize<T>(light - p) : glsl_normalize<T>(light);
}
glm::dvec3 light_vector(const Light& light, const glm::dvec3& p);
// v: unit vector from the surface point towards the camera.
template <typename T>
Vec3<T> view_vector(const Vec3<T>& camera, const Vec3<T>& p) {
    return glsl_normalize<T>(camera - p);
}
// r = normalize(2<n,l>n - l): l reflected about n.
template <typename T>
Vec3<T> reflection_vector(const Vec3<T>& n, const Vec3<T>& l) {
    return glsl_normalize<T>(T(2) * glm::dot(n, l) * n - l);
}
// h = normalize(l + v).
template <typename T>
Vec3<T> half_vector(const Vec3<T>& l, const Vec3<T>& v) {
    return glsl_normalize<T>(l + v);
}

// The terms take their cosines already clamped (clamped_dot above, or however
// the formulation writes it), so one evaluation of the geometry serves every
// way of weighting the terms.
// I_a = k_a
template <typename T>
T ambient_term(T ka) {
    return ka;
}
// I_d = k_d <n, l>
template <typename T>
T diffuse_term(T kd, T n_dot_l) {
    return kd * n_dot_l;
}
// I_s = k_s <r, v>^s (Phong)
template <typename T>
T phong_specular_term(T ks, T r_dot_v, T shininess) {
    return ks * glsl_pow(r_dot_v, shininess);
}
// I_s = k_s <n, h>^s (Blinn-Phong)
template <typename T>
T blinn_specular_term(T ks, T n_dot_h, T shininess) {
    return ks * glsl_pow(n_dot_h, shininess);
}

}  // namespace glint
