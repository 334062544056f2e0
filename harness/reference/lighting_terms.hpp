#pragma once
// The handout's lighting equations, one small function per term, in double
// precision. Every dot product is clamped to [0, 1] as the handout's hint says.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace glint {

double clamped_dot(const glm::dvec3& a, const glm::dvec3& b);

// Object-space normal to world space with (M^-1)^T; not renormalised here.
glm::dvec3 world_normal(const glm::dmat3& normal_matrix, const glm::dvec3& object_normal);

// l: unit vector from the surface point towards the light.
glm::dvec3 light_vector(const Light& light, const glm::dvec3& p);
// v: unit vector from the surface point towards the camera.
glm::dvec3 view_vector(const glm::dvec3& camera, const glm::dvec3& p);
// r = normalize(2<n,l>n - l): l reflected about n.
glm::dvec3 reflection_vector(const glm::dvec3& n, const glm::dvec3& l);
// h = normalize(l + v).
glm::dvec3 half_vector(const glm::dvec3& l, const glm::dvec3& v);

// I_a = k_a
double ambient_term(double ka);
// I_d = k_d <n, l>
double diffuse_term(double kd, const glm::dvec3& n, const glm::dvec3& l);
// I_s = k_s <r, v>^s (Phong)
double phong_specular_term(double ks, const glm::dvec3& r, const glm::dvec3& v, double shininess);
// I_s = k_s <n, h>^s (Blinn-Phong)
double blinn_specular_term(double ks, const glm::dvec3& n, const glm::dvec3& h, double shininess);

}  // namespace glint

namespace glint {

// GLSL's pow(x, y): undefined for x < 0, and NaN on the drivers glint knows
// (exp2(y * log2(x))); C's pow would give a real answer for integer y.
double glsl_pow(double x, double y);

}  // namespace glint
