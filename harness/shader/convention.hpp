#pragma once
// Shader conventions: how the sources a student hands in become what a
// compiler sees. ShaderLabWeb passes them through; three.js's ShaderMaterial
// puts a prelude before each stage (its built-in uniforms and attributes and,
// in WebGL 2, the GLSL ES 3.00 defines that keep WebGL 1 code working);
// RawShaderMaterial adds nothing (it only names the built-ins the same way,
// which binding.cpp binds by default under every three.js convention), unless
// it is made with glslVersion: THREE.GLSL3, where three.js puts
// `#version 300 es` before each stage (three-glsl3) and nothing else.
#include <optional>
#include <string_view>

#include "shader/shader_source.hpp"

namespace glint {

enum class Convention { shaderlab, three, three_raw, three_glsl3 };

// "shaderlab", "three", "three-raw", "three-glsl3"
std::optional<Convention> parse_convention(std::string_view name);
std::string_view convention_name(Convention convention);

// The sources as the convention compiles them. Each file's prelude_lines says
// how many lines come before the student's first, so that diagnostics map back.
ShaderPair apply_convention(Convention convention, const ShaderPair& student);

// Under three-raw, a stage with no #version is GLSL ES 1.00, as three.js
// compiles it. When such a stage was rejected and uses GLSL ES 3.00's own
// syntax (a file-scope `in`/`out`, `layout`), one line saying what to do:
// "" otherwise.
std::string glsl3_hint(Convention convention, const ShaderFile& student);

}  // namespace glint
