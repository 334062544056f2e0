#pragma once
// Each task's lighting model as a composition of the terms in
// lighting_terms.hpp, in two steps that mirror the two halves of a
// Formulation: the geometry gives, at one point, the cosines <n,l> and <r,v>
// (or <n,h>) as the shader writes them (`term_sample`); the composition weighs
// the terms I_a, I_d, I_s by the material and combines them into a colour
// (`compose`). Templates over the scalar type: double for the reference,
// float for the conditioning estimate.
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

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
// Which of the terms `compose` adds up: all of them, or the two halves a
// shader computing I_s in another stage than I_a + I_d adds up itself.
enum class Terms { all, without_specular, specular_only };

template <typename T>
Vec3<T> compose(const ModelInputs<T>& in, const Composition& c, const TermSample<T>& s, Terms terms = Terms::all);

// Both steps at once, at world position p with normal n seen from `camera`.
glm::dvec3 shade(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera);

// l and v as the geometry writes them (reversed or unnormalised in some mistakes).
template <typename T>
Vec3<T> light_vector_as_written(const ModelInputs<T>& in, const Geometry& g, const Vec3<T>& p);
template <typename T>
Vec3<T> view_vector_as_written(const Geometry& g, const Vec3<T>& camera, const Vec3<T>& p);

// ---- definitions: inline, as they run once per sample of every formulation judged ----

namespace model_detail {

template <typename T>
T clamp_as_written(DotClamp how, T cosine) {
    return how == DotClamp::clamp01 ? std::clamp(cosine, T(0), T(1)) : std::max(cosine, T(0));
}

// The specular vector's cosine: Phong's <r,v> or Blinn-Phong's <n,h>, as written.
template <typename T>
T specular_cosine(const ModelInputs<T>& in, const Geometry& g, const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v) {
    const bool blinn = uses_half_vector(in.task) != g.phong_blinn_swapped;
    if (blinn) {
        const Vec3<T> h = g.half_not_normalised ? l + v : half_vector(l, v);
        return glm::dot(n, h);
    }
    const Vec3<T> n_r = g.normal_normalised_in_reflect_only ? glsl_normalize(n) : n;
    Vec3<T> r(0);
    switch (g.reflection) {
        case ReflectionAsWritten::handout: r = reflection_vector(n_r, l); break;
        case ReflectionAsWritten::builtin: r = T(2) * glm::dot(n_r, l) * n_r - l; break;
        case ReflectionAsWritten::wrong_sign: r = -reflection_vector(n_r, l); break;
        case ReflectionAsWritten::from_clamped_dot: r = glsl_normalize(T(2) * std::max(glm::dot(n_r, l), T(0)) * n_r - l); break;
        case ReflectionAsWritten::swapped: r = glsl_normalize(T(2) * glm::dot(n_r, l) * l - n_r); break;
    }
    return glm::dot(r, v);
}

template <typename T>
Vec3<T> gamma_corrected(const Vec3<T>& c) {
    const T inv = T(1) / T(2.2);
    return {std::pow(std::max(c.r, T(0)), inv), std::pow(std::max(c.g, T(0)), inv), std::pow(std::max(c.b, T(0)), inv)};
}

}  // namespace model_detail

template <typename T>
ModelInputs<T> model_inputs(const Scene& scene) {
    const Material& m = scene.material;
    ModelInputs<T> in;
    in.task = scene.task;
    in.light_type = scene.light.type;
    in.light = Vec3<T>(scene.light.type == LightType::point ? scene.light.position : scene.light.direction);
    in.light_color = Vec3<T>(scene.light.color.value_or(glm::dvec3(1.0)));
    in.object_color = Vec3<T>(m.object_color);
    in.ka = T(m.ka.value_or(0.0));
    in.kd = T(m.kd.value_or(0.0));
    in.ks = T(m.ks.value_or(0.0));
    in.shininess = T(m.shininess.value_or(1.0));
    return in;
}

template <typename T>
Vec3<T> light_vector_as_written(const ModelInputs<T>& in, const Geometry& g, const Vec3<T>& p) {
    const bool point = in.light_type == LightType::point;
    const bool reversed = g.light_vector == LightAsWritten::reversed;
    const bool as_direction = point && g.light_vector == LightAsWritten::position_as_direction;
    const bool as_point = !point && g.light_vector == LightAsWritten::direction_as_position;
    if (!reversed && g.light_normalised && !as_direction && !as_point) return light_vector(in.light_type, in.light, p);
    Vec3<T> l = (point && !as_direction) || as_point ? in.light - p : in.light;
    if (reversed) l = -l;
    return g.light_normalised ? glsl_normalize(l) : l;
}

template <typename T>
Vec3<T> view_vector_as_written(const Geometry& g, const Vec3<T>& camera, const Vec3<T>& p) {
    if (!g.view_reversed && g.view_normalised) return view_vector(camera, p);
    Vec3<T> v = camera - p;
    if (g.view_reversed) v = -v;
    return g.view_normalised ? glsl_normalize(v) : v;
}

template <typename T>
TermSample<T> term_sample(const ModelInputs<T>& in, const Geometry& g, const SurfacePoint<T>& at) {
    const Vec3<T> l = light_vector_as_written(in, g, at.light_from);
    TermSample<T> s;
    s.n_dot_l = glm::dot(at.normal, l);
    if (in.task == Task::lambert) return s;
    const Vec3<T> v = view_vector_as_written(g, at.camera, at.view_from);
    s.specular_dot = model_detail::specular_cosine(in, g, at.normal, l, v);
    if (g.diffuse_from_half) s.n_dot_l = glm::dot(at.normal, half_vector(l, v));
    return s;
}

namespace model_detail {

// I_d's cosine as the composition writes it.
template <typename T>
T diffuse_cosine(const Composition& c, T n_dot_l) {
    switch (c.diffuse_cosine) {
        case DiffuseCosine::clamped: break;
        case DiffuseCosine::unclamped: return n_dot_l;
        case DiffuseCosine::absolute: return std::abs(n_dot_l);
        case DiffuseCosine::half_lambert: return T(0.5) * n_dot_l + T(0.5);
    }
    return clamp_as_written(c.dot_clamp, n_dot_l);
}

}  // namespace model_detail

template <typename T>
Vec3<T> compose(const ModelInputs<T>& in, const Composition& c, const TermSample<T>& s, Terms terms) {
    const T n_dot_l = model_detail::diffuse_cosine(c, s.n_dot_l);
    Vec3<T> colour;
    if (in.task == Task::lambert) {
        // Task 1: colour = objectColor * I_d with k_d = 1.
        colour = in.object_color * diffuse_term(T(1), n_dot_l);
    } else {
        const Vec3<T> light_color = c.light_color_ignored ? Vec3<T>(1) : in.light_color;
        const T shininess = in.shininess * T(c.exponent_factor);
        T base = c.unclamped_pow_base ? s.specular_dot : model_detail::clamp_as_written(c.dot_clamp, s.specular_dot);
        const T ks = c.ks_omitted ? T(1) : in.ks;
        if (c.ks_inside_pow) base *= ks;
        const bool blinn = uses_half_vector(in.task);
        const T I_a = ambient_term(in.ka);
        const T I_d = diffuse_term(c.kd_omitted ? T(1) : in.kd, n_dot_l);
        const T specular_k = c.ks_inside_pow ? T(1) : ks;
        T I_s = terms == Terms::without_specular                     ? T(0)
                : c.gate_specular_by_diffuse && s.n_dot_l <= T(0) ? T(0)
                : blinn                                           ? blinn_specular_term(specular_k, base, shininess)
                                                                  : phong_specular_term(specular_k, base, shininess);
        if (c.specular_times_diffuse) I_s *= model_detail::clamp_as_written(c.dot_clamp, s.n_dot_l);
        const Vec3<T> surface = in.object_color * light_color * (c.light_color_twice ? light_color : Vec3<T>(1));
        const Vec3<T> ambient = c.ambient_without_object_color  ? I_a * light_color
                                : c.ambient_without_light_color ? I_a * in.object_color
                                                                : I_a * surface;
        const Vec3<T> specular_color = c.specular_times_object_color ? surface : light_color;
        if (terms == Terms::specular_only) return I_s * specular_color;
        colour = ambient + I_d * surface + I_s * specular_color;
    }
    if (c.colour_clamped) colour = glm::clamp(colour, Vec3<T>(0), Vec3<T>(1));
    return c.gamma_applied ? model_detail::gamma_corrected(colour) : colour;
}

}  // namespace glint
