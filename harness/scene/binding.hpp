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

// --bind SAMPLER=R,G,B[,A]: a 1x1 texture of that colour (0..1), stored as
// float so that the shader reads it exactly. --bind SAMPLER=SEMANTIC (a vec3
// colour such as "Object Color", or a float as a grey, alpha 1): a 1x1
// texture of that case's value.
struct TextureBinding {
    std::string name;
    GlslType type = GlslType::sampler2d;
    std::array<double, 4> rgba{1.0, 1.0, 1.0, 1.0};
    const Semantic* semantic = nullptr;
};

// An attribute the mesh feeds (position, normal, uv), or, with semantic
// `constant`, one no ShaderLabWeb mesh provides (a course's `in vec3 aColor`)
// bound to a value every vertex reads: --bind ATTR=R,G,B[,A] (`value`) or
// --bind ATTR=SEMANTIC, a colour or float semantic evaluated per case
// (`colour`). GL reads it as the generic attribute (glVertexAttrib4f with the
// array disabled): x, y, z default to 0 and w to 1, so a vec3 gets w = 1 and a
// float reads the first component.
struct AttributeBinding {
    std::string name;
    GlslType type = GlslType::unknown;
    AttributeSemantic semantic = AttributeSemantic::position;
    std::array<double, 4> value{0.0, 0.0, 0.0, 1.0};
    const Semantic* colour = nullptr;
};

struct Binding {
    std::vector<UniformBinding> uniforms;
    std::vector<AttributeBinding> attributes;
    std::vector<TextureBinding> textures;
    // Active samplers no --bind gives a texture: the image depends on data
    // glint does not have, so the check cannot judge it ("cannot check", exit 5).
    std::vector<std::string> unbound_samplers;
    std::vector<std::string> warnings;
    // Uniforms the source declares that glslang finds inactive but whose names
    // (or --bind) say they carry the light: "lightPosition" for a point light.
    // A shader that never reads its point-light input cannot take a point light;
    // the n/a such a case gets names them.
    struct InactiveLightInput {
        std::string name;
        LightRole role = LightRole::none;
    };
    std::vector<InactiveLightInput> inactive_light_inputs;

    bool binds(std::string_view semantic_name) const;  // directly or in an expression
    bool binds(LightRole role) const;                   // a semantic of that role, directly or in an expression
    bool headlight() const { return binds("Headlight Position"); }
    // "cannot check: ..." naming each unbound sampler and the flag that binds it; "" when none.
    std::string cannot_check_reason() const;
    bool needs(AttributeSemantic a) const;
};

// --bind NAME=SEMANTIC or NAME=CONSTANT, keyed by variable name.
using BindOverrides = std::map<std::string, std::string>;
BindOverrides parse_bind_flags(const std::vector<std::string>& flags);  // throws InputError

// Throws InputError naming every active variable that cannot be bound, with the --bind to use.
// `declared_uniforms` (declared_uniform_names of both stages) lets it name
// the inactive light inputs.
Binding resolve_binding(const Reflection& reflection, const BindOverrides& overrides,
                        Convention convention = Convention::shaderlab,
                        const std::vector<std::string>& declared_uniforms = {});

// Which light a shader can take: decided by the light semantics it binds. A
// headlight takes every case: each case's light moves to its camera. An active
// light-type switch (a uniform bound to "Directional Light?", "Point Light?" or
// "Light Type") takes both kinds: the shader chooses per case, so every case
// runs and both branches are judged, whichever light vectors it binds.
// Without one, a shader that binds only one kind's vector takes only that kind.
enum class LightSupport { point, directional, both, hard_coded, headlight };
LightSupport light_support(const Binding& binding);
bool supports(LightSupport support, LightType type);
// For a case the shader cannot take: "" or one line naming the declared but
// inactive inputs of that case's kind (or its inactive switch).
std::string inactive_light_warning(const Binding& binding, LightType type);

struct UniformValue {
    std::string name;
    Value value;
    // The RGBA of a sampler bound to a semantic: the renderer makes it the
    // sampler's 1x1 texture and uploads no uniform.
    bool texel = false;
    // The vec4 generic value of an attribute bound to a constant or a semantic
    // (AttributeSemantic::constant): the renderer hands it to glVertexAttrib4f,
    // never to a uniform.
    bool attribute = false;
};
// The generic value `attribute` (a constant attribute) reads in this case: the
// `attribute` entry of `uniforms` by its name, else its constant.
std::array<double, 4> attribute_value(const AttributeBinding& attribute, const std::vector<UniformValue>& uniforms);
// Values for one case. Throws InputError when the scene lacks a quantity a
// --bind names (a Lambert case has no "Specular"), except for the light vector
// of the other light type, which a shader that takes both kinds receives as
// zero. A uniform bound by its name that the scene lacks (a Phong shader's ks
// handed in for Lambert) is 0, and `warnings` (when given) gets one line naming it.
std::vector<UniformValue> evaluate_uniforms(const Binding& binding, const Scene& scene,
                                            std::vector<std::string>* warnings = nullptr);

}  // namespace glint
