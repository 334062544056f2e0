#pragma once
// The scene model: one description of camera, model transform, light and
// material that drives both the GL uniform upload (through semantics.hpp) and
// the CPU reference. Every derived quantity (matrices, camera position) is
// computed here once, in double precision, following ShaderLabWeb's formulas.
#include <memory>
#include <optional>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "mesh/mesh.hpp"
#include "scene/task.hpp"

namespace glint {

// ShaderLabWeb's Model Matrix: T(position) * R(angle in degrees, axis) * S(scale).
struct ModelTransform {
    glm::dvec3 position{0.0};
    glm::dvec3 rotation_axis{0.0, 0.0, 1.0};
    double rotation_angle_deg = 0.0;
    glm::dvec3 scale{1.0};

    glm::dmat4 matrix() const;
};

enum class Projection { perspective, orthographic };

struct Camera {
    glm::dvec3 position{0.0, 0.0, 4.0};
    glm::dvec3 target{0.0};
    double near_plane = 0.1;
    double far_plane = 100.0;
    Projection projection = Projection::perspective;
    double perspective_fov_deg = 45.0;  // vertical field of view
    double orthographic_fov = 3.0;      // full view height in world units

    glm::dmat4 camera_to_world() const;  // ShaderLabWeb's C: lookAt with up (0,1,0)
    glm::dmat4 view() const;             // inverse(C)
    glm::dmat4 projection_matrix(double aspect) const;
};

enum class LightType { point, directional };

struct Light {
    LightType type = LightType::point;
    glm::dvec3 position{0.0};   // point light, world space
    glm::dvec3 direction{0.0};  // directional light: the vector towards the light, any length
    std::optional<glm::dvec3> color;  // only for tasks whose model reads it
};

struct Material {
    glm::dvec3 object_color{1.0};
    std::optional<double> ka, kd, ks, shininess;  // only for tasks whose model reads them
};

struct Scene {
    std::string name;
    Task task = Task::lambert;
    std::shared_ptr<const Mesh> mesh;
    ModelTransform model;
    Camera camera;
    Light light;
    Material material;
    int width = 128;
    int height = 128;

    double aspect() const { return double(width) / double(height); }
    glm::dmat4 model_matrix() const { return model.matrix(); }
    glm::dmat4 view_matrix() const { return camera.view(); }
    glm::dmat4 projection_matrix() const { return camera.projection_matrix(aspect()); }
    // (M^-1)^T of the upper 3x3 of the model matrix: object-space normals to world space.
    glm::dmat3 normal_matrix() const;
    glm::dvec3 camera_position() const { return camera.position; }
};

}  // namespace glint
