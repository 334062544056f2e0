#pragma once
// --param KEY=VALUE: scene parameters that override every case's own, for
// shaders that bake constants in (a hard-coded shininess of 32, a fixed light
// direction). Applied to the scenes before they run, so one scene still drives
// both the GL upload and the CPU reference.
//
// Keys are those of the case format (docs/case-format.md): material.ka (or ka),
// material.kd, material.ks, material.shininess, material.object_color (or
// object_color), light.color, light.position, light.direction. light.position
// turns every case's light into that point light, light.direction into that
// directional light (the vector towards the light), whatever the case had;
// light.position=camera makes it a headlight: each case's light moves to that
// case's camera (a point light there).
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace glint {

struct ParamOverrides {
    std::optional<double> ka, kd, ks, shininess;
    std::optional<glm::dvec3> object_color, light_color, light_position, light_direction;
    bool light_at_camera = false;  // light.position=camera

    bool moves_light() const { return light_position || light_direction || light_at_camera; }

    bool empty() const;
    // "ka=0.1, light.direction=(-1, 1, 1)": for reports.
    std::string describe() const;
};

// Throws InputError for an unknown key, a value of the wrong arity or not a
// finite number, a zero light direction, both light.position and
// light.direction, a key given twice, and a parameter `task`'s model does not read.
ParamOverrides parse_param_flags(const std::vector<std::string>& flags, Task task);

void apply_param_overrides(const ParamOverrides& params, Scene& scene);

// A headlight: the scene's light becomes a point light at its camera, keeping its colour.
void move_light_to_camera(Scene& scene);

}  // namespace glint
