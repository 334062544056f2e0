#include "reference/lighting_model.hpp"

#include <glm/geometric.hpp>

namespace glint {
namespace {

bool uses_half_vector(Task task) { return task == Task::blinn_phong || task == Task::flat; }

// Task 1: colour = objectColor * I_d with k_d = 1.
template <typename T>
Vec3<T> lambert(const ModelInputs<T>& in, const Formulation& f, const Vec3<T>& p, const Vec3<T>& n) {
    const Vec3<T> l = light_vector_as_written(in, f, p);
    return in.object_color * diffuse_term(T(1), n, l);
}

// I_s with the formulation's choices: Phong's <r,v> or Blinn-Phong's <n,h>.
template <typename T>
T specular(const ModelInputs<T>& in, const Formulation& f, const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v) {
    const T s = in.shininess * T(f.exponent_factor);
    const bool blinn = uses_half_vector(in.task) != f.phong_blinn_swapped;
    if (f.gate_specular_by_diffuse && glm::dot(n, l) <= T(0)) return T(0);
    if (blinn) {
        const Vec3<T> h = half_vector(l, v);
        if (f.unclamped_pow_base) return in.ks * glsl_pow(glm::dot(n, h), s);
        return blinn_specular_term(in.ks, n, h, s);
    }
    Vec3<T> r = reflection_vector(n, l);
    if (f.reflect_wrong_sign) r = -r;
    if (f.unclamped_pow_base) return in.ks * glsl_pow(glm::dot(r, v), s);
    return phong_specular_term(in.ks, r, v, s);
}

// Tasks 2-5: (I_a + I_d) * objectColor * lightColor + I_s * lightColor.
template <typename T>
Vec3<T> phong_family(const ModelInputs<T>& in, const Formulation& f, const Vec3<T>& p, const Vec3<T>& n,
                     const Vec3<T>& camera) {
    const Vec3<T> light_color = f.light_color_ignored ? Vec3<T>(1) : in.light_color;
    const Vec3<T> l = light_vector_as_written(in, f, p);
    const Vec3<T> v = view_vector_as_written(f, camera, p);
    const T I_a = ambient_term(in.ka);
    const T I_d = diffuse_term(in.kd, n, l);
    const T I_s = specular(in, f, n, l, v);
    const Vec3<T> surface = in.object_color * light_color;
    const Vec3<T> ambient = f.ambient_without_object_color ? I_a * light_color : I_a * surface;
    const Vec3<T> specular_color = f.specular_times_object_color ? surface : light_color;
    return ambient + I_d * surface + I_s * specular_color;
}

}  // namespace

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
Vec3<T> light_vector_as_written(const ModelInputs<T>& in, const Formulation& f, const Vec3<T>& p) {
    if (!f.light_reversed && f.light_normalised) return light_vector(in.light_type, in.light, p);
    Vec3<T> l = in.light_type == LightType::point ? in.light - p : in.light;
    if (f.light_reversed) l = -l;
    return f.light_normalised ? glsl_normalize(l) : l;
}

template <typename T>
Vec3<T> view_vector_as_written(const Formulation& f, const Vec3<T>& camera, const Vec3<T>& p) {
    if (!f.view_reversed && f.view_normalised) return view_vector(camera, p);
    Vec3<T> v = camera - p;
    if (f.view_reversed) v = -v;
    return f.view_normalised ? glsl_normalize(v) : v;
}

template <typename T>
Vec3<T> shade(const ModelInputs<T>& in, const Formulation& f, const Vec3<T>& p, const Vec3<T>& n, const Vec3<T>& camera) {
    if (in.task == Task::lambert) return lambert(in, f, p, n);
    return phong_family(in, f, p, n, camera);
}

glm::dvec3 shade(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera) {
    return shade(model_inputs<double>(scene), f, p, n, camera);
}

#define GLINT_INSTANTIATE_MODEL(T)                                                                          \
    template ModelInputs<T> model_inputs<T>(const Scene&);                                                  \
    template Vec3<T> shade<T>(const ModelInputs<T>&, const Formulation&, const Vec3<T>&, const Vec3<T>&,   \
                              const Vec3<T>&);                                                             \
    template Vec3<T> light_vector_as_written<T>(const ModelInputs<T>&, const Formulation&, const Vec3<T>&); \
    template Vec3<T> view_vector_as_written<T>(const Formulation&, const Vec3<T>&, const Vec3<T>&);
GLINT_INSTANTIATE_MODEL(float)
GLINT_INSTANTIATE_MODEL(double)
#undef GLINT_INSTANTIATE_MODEL

}  // namespace glint
