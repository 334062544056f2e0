#pragma once
// Binding: which scene quantity feeds each active shader variable. Resolved
// once per program from glslang's reflection, the contract's default names and
// the user's --bind flags; evaluated per case against that case's scene.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "scene/semantics.hpp"
#include "scene/value.hpp"
#include "shader/glslang_validator.hpp"

namespace glint {

struct UniformBinding {
    std::string name;
    GlslType type = GlslType::unknown;
    const Semantic* semantic = nullptr;  // either a semantic ...
    std::optional<Value> constant;       // ... or a constant from --bind NAME=VALUE
};

struct AttributeBinding {
    std::string name;
    GlslType type = GlslType::unknown;
    AttributeSemantic semantic = AttributeSemantic::position;
};

struct Binding {
    std::vector<UniformBinding> uniforms;
    std::vector<AttributeBinding> attributes;
    std::vector<std::string> warnings;

    bool binds(std::string_view semantic_name) const;
    bool needs(AttributeSemantic a) const;
};

// --bind NAME=SEMANTIC or NAME=CONSTANT, keyed by variable name.
using BindOverrides = std::map<std::string, std::string>;
BindOverrides parse_bind_flags(const std::vector<std::string>& flags);  // throws InputError

// Throws InputError naming every active variable that cannot be bound, with the --bind to use.
Binding resolve_binding(const Reflection& reflection, const BindOverrides& overrides);

// Which light a shader can take: decided by the light semantics it binds.
enum class LightSupport { point, directional, both, hard_coded };
LightSupport light_support(const Binding& binding);
bool supports(LightSupport support, LightType type);

struct UniformValue {
    std::string name;
    Value value;
};
// Values for one case. Throws InputError when the scene lacks a bound quantity
// (a Lambert case has no "Specular"), except for the light vector of the other
// light type, which a shader that takes both kinds receives as zero.
std::vector<UniformValue> evaluate_uniforms(const Binding& binding, const Scene& scene);

}  // namespace glint
