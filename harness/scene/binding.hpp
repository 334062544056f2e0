#pragma once
// Binding: which scene quantity feeds each active shader variable. Resolved
// once per program from glslang's reflection, the contract's default names and
// the user's --bind flags; evaluated per case against that case's scene.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/bind_expression.hpp"
#include "scene/scene.hpp"
#include "scene/semantics.hpp"
#include "shader/glsl_value.hpp"
#include "shader/glslang_validator.hpp"

namespace glint {

struct UniformBinding {
    std::string name;
    GlslType type = GlslType::unknown;
    const Semantic* semantic = nullptr;  // a semantic, in the form `type` takes (a vec3 as a vec4, ...) ...
    std::shared_ptr<const BindExpression> expression;  // ... a product of semantics ...
    std::optional<Value> constant;       // ... or a constant from --bind NAME=VALUE
    // Bound by its name (the contract, a convention's built-ins), not by --bind:
    // where the task's scene does not define it, it is 0, as ShaderLabWeb leaves
    // a uniform nothing sets.
    bool by_name = false;
};

// --bind SAMPLER=R,G,B[,A]: a 1x1 texture of that colour (0..1).
struct TextureBinding {
    std::string name;
    GlslType type = GlslType::sampler2d;
    std::array<double, 4> rgba{1.0, 1.0, 1.0, 1.0};
};

struct AttributeBinding {
    std::string name;
    GlslType type = GlslType::unknown;
    AttributeSemantic semantic = AttributeSemantic::position;
};

struct Binding {
    std::vector<UniformBinding> uniforms;
    std::vector<AttributeBinding> attributes;
    std::vector<TextureBinding> textures;
    // Active samplers no --bind gives a texture: the image depends on data
    // glint does not have, so the check cannot judge it ("cannot check", exit 5).
    std::vector<std::string> unbound_samplers;
    std::vector<std::string> warnings;

    bool binds(std::string_view semantic_name) const;  // directly or in an expression
    bool headlight() const { return binds("Headlight Position"); }
    // "cannot check: ..." naming each unbound sampler and the flag that binds it; "" when none.
    std::string cannot_check_reason() const;
    bool needs(AttributeSemantic a) const;
};

// --bind NAME=SEMANTIC or NAME=CONSTANT, keyed by variable name.
using BindOverrides = std::map<std::string, std::string>;
BindOverrides parse_bind_flags(const std::vector<std::string>& flags);  // throws InputError

// Throws InputError naming every active variable that cannot be bound, with the --bind to use.
Binding resolve_binding(const Reflection& reflection, const BindOverrides& overrides,
                        Convention convention = Convention::shaderlab);

// Which light a shader can take: decided by the light semantics it binds. A
// headlight takes every case: each case's light moves to its camera.
enum class LightSupport { point, directional, both, hard_coded, headlight };
LightSupport light_support(const Binding& binding);
bool supports(LightSupport support, LightType type);

struct UniformValue {
    std::string name;
    Value value;
};
// Values for one case. Throws InputError when the scene lacks a quantity a
// --bind names (a Lambert case has no "Specular"), except for the light vector
// of the other light type, which a shader that takes both kinds receives as
// zero. A uniform bound by its name that the scene lacks (a Phong shader's ks
// handed in for Lambert) is 0, and `warnings` (when given) gets one line naming it.
std::vector<UniformValue> evaluate_uniforms(const Binding& binding, const Scene& scene,
                                            std::vector<std::string>* warnings = nullptr);

}  // namespace glint
