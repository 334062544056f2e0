#pragma once
// Shader conventions: how the sources a student hands in become what a
// compiler sees. ShaderLabWeb passes them through; three.js's ShaderMaterial
// puts a prelude before each stage (its built-in uniforms and attributes and,
// in WebGL 2, the GLSL ES 3.00 defines that keep WebGL 1 code working);
// RawShaderMaterial adds nothing (it only names the built-ins the same way,
// which binding.cpp binds by default under either three.js convention).
#include <optional>
#include <string_view>

#include "shader/shader_source.hpp"

namespace glint {

enum class Convention { shaderlab, three, three_raw };

std::optional<Convention> parse_convention(std::string_view name);  // "shaderlab", "three", "three-raw"
std::string_view convention_name(Convention convention);

// The sources as the convention compiles them. Each file's prelude_lines says
// how many lines come before the student's first, so that diagnostics map back.
ShaderPair apply_convention(Convention convention, const ShaderPair& student);

}  // namespace glint
