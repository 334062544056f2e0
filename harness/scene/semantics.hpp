#pragma once
// Semantics: the named scene quantities a shader variable can be bound to.
// Names are ShaderLabWeb's "attach to" entries verbatim, plus the scene's light
// and material parameters and a few common outside ShaderLabWeb. This table is
// the single place where a scene turns into shader inputs.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scene/scene.hpp"
#include "shader/convention.hpp"
#include "shader/glsl_value.hpp"

namespace glint {

enum class SemanticKind { uniform, attribute };

// `constant`: no mesh array feeds it; every vertex reads one generic value
// (--bind ATTR=R,G,B or ATTR="Object Color"; AttributeBinding holds it).
enum class AttributeSemantic { position, normal, texture_coordinates, constant };

struct Semantic {
    std::string_view name;
    SemanticKind kind;
    GlslType type;
    // For uniforms: the value in this scene, or nullopt when the scene does not
    // define it (a Lambert scene has no "Specular"; a point light no "Light Direction").
    std::optional<Value> (*evaluate)(const Scene&);
    AttributeSemantic attribute = AttributeSemantic::position;
};

std::span<const Semantic> all_semantics();

// Whether `semantic` can fill a uniform of `type`: its own type, or another
// form of the same quantity. A vec3 fills a vec4 with w = 1 for a point (a
// position), w = 0 for a direction, alpha 1 for a colour; a mat4 of an affine
// transform fills a mat3 with its upper 3x3 (GLSL's mat3(m)); a normal matrix
// fills a mat4 as the 4x4 inverse-transpose (WebGL2 Fundamentals'
// u_worldInverseTranspose), a rotation as the 4x4 with no translation.
bool provides(const Semantic& semantic, GlslType type);
// The value as `type` (provides() must hold); nullopt where the scene does not define it.
std::optional<Value> evaluate_as(const Semantic& semantic, GlslType type, const Scene& scene);
// The w a vec3 semantic gets in a vec4: 1 (point, colour), 0 (direction); nullopt: none makes sense.
std::optional<double> vec4_w(const Semantic& semantic);
// What a semantic says about the case's light: its point-light vector ("Light
// Position", "View Light Position"), its directional one ("Light Direction",
// "View Light Direction"), or which kind it is (a light-type switch:
// "Directional Light?", "Point Light?", "Light Type").
enum class LightRole { none, point, directional, light_type };
LightRole light_role(const Semantic& semantic);
// Case-insensitive lookup by name.
const Semantic* find_semantic(std::string_view name);
// The semantic a variable is bound to when no --bind names it: the uniform
// contract of the reference shaders (mMatrix, lightPosition, ...) and
// ShaderLabWeb's attribute names; under --convention three or three-raw, the
// names three.js gives its built-in uniforms and attributes (modelMatrix,
// normalMatrix as the view-space normal matrix, position, normal, uv, ...).
const Semantic* default_semantic_for(std::string_view variable_name, Convention convention = Convention::shaderlab);

}  // namespace glint
