#include "scene/scene.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace glint {

glm::dmat4 ModelTransform::matrix() const {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), position);
    // glm::rotate normalises the axis and builds the right-handed Rodrigues
    // rotation, exactly what ShaderLabWeb's algebra.js R() does.
    if (rotation_angle_deg != 0.0 && glm::length(rotation_axis) > 0.0)
        m = glm::rotate(m, glm::radians(rotation_angle_deg), rotation_axis);
    return glm::scale(m, scale);
}

glm::dmat4 Camera::camera_to_world() const {
    const glm::dvec3 up{0.0, 1.0, 0.0};
    const glm::dvec3 ez = glm::normalize(position - target);
    const glm::dvec3 ex = glm::normalize(glm::cross(up, ez));
    const glm::dvec3 ey = glm::cross(ez, ex);
    glm::dmat4 c(1.0);
    c[0] = glm::dvec4(ex, 0.0);
    c[1] = glm::dvec4(ey, 0.0);
    c[2] = glm::dvec4(ez, 0.0);
    c[3] = glm::dvec4(position, 1.0);
    return c;
}

glm::dmat4 Camera::view() const { return glm::inverse(camera_to_world()); }

glm::dmat4 Camera::projection_matrix(double aspect) const {
    const double n = near_plane, f = far_plane;
    glm::dmat4 p(0.0);
    if (projection == Projection::perspective) {
        const double cot = 1.0 / std::tan(glm::radians(perspective_fov_deg) / 2.0);
        p[0][0] = cot / aspect;
        p[1][1] = cot;
        p[2][2] = -(n + f) / (f - n);
        p[2][3] = -1.0;
        p[3][2] = -2.0 * n * f / (f - n);
    } else {
        // ShaderLabWeb's non-standard orthographic matrix: no z translation, so
        // the visible eye-space depth range is +-(f-n)/2 around the eye.
        const double w = orthographic_fov * aspect, h = orthographic_fov;
        p[0][0] = 2.0 / w;
        p[1][1] = 2.0 / h;
        p[2][2] = -2.0 / (f - n);
        p[3][3] = 1.0;
    }
    return p;
}

glm::dmat3 Scene::normal_matrix() const { return glm::transpose(glm::inverse(glm::dmat3(model_matrix()))); }

}  // namespace glint
