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
#include "scene/value.hpp"

namespace glint {

enum class SemanticKind { uniform, attribute };

enum class AttributeSemantic { position, normal, texture_coordinates };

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
// Case-insensitive lookup by name.
const Semantic* find_semantic(std::string_view name);
// The semantic a variable is bound to when no --bind names it: the uniform
// contract of the reference shaders (mMatrix, lightPosition, ...) and
// ShaderLabWeb's attribute names.
const Semantic* default_semantic_for(std::string_view variable_name);

}  // namespace glint
