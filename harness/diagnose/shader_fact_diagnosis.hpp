#pragma once
// The diagnosis a shader's own text gives (shader/shader_facts.hpp), ahead of
// any guess from its image: a varying the vertex shader never writes, or a
// fragment colour no light uniform reaches. Named only for a pair that fails:
// a fact about a passing shader is no mistake.
#include <optional>
#include <string>
#include <vector>

#include "diagnose/diagnosis.hpp"
#include "scene/binding.hpp"
#include "shader/shader_facts.hpp"

namespace glint {

// The declared uniforms (active or not) that carry the light: bound, by --bind
// or by name, to Light Position, Light Direction or Light Color. Empty when a
// headlight binding makes the light the camera's position, which a shader may
// use without any light uniform.
struct LightUniforms {
    std::vector<std::string> placement;  // Light Position or Light Direction
    std::vector<std::string> colour;     // Light Color
};
LightUniforms light_uniforms(const ShaderFacts& facts, const Binding& binding, const BindOverrides& overrides,
                             Convention convention);

// `vertex_file`: the name messages give the vertex shader.
std::optional<Diagnosis> shader_fact_diagnosis(const ShaderFacts& facts, const LightUniforms& light,
                                               const std::string& vertex_file);

}  // namespace glint
