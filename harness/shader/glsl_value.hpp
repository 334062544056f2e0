#pragma once
// A typed GLSL value as the harness hands it to GL: the type from reflection and
// the components in double precision (column-major for matrices). Uploading
// converts to float32 once, at the GL boundary, as ShaderLabWeb's JS does.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

enum class GlslType {
    float_, vec2, vec3, vec4,
    int_, ivec2, ivec3, ivec4,
    uint_,
    bool_, bvec2, bvec3, bvec4,
    mat2, mat3, mat4,
    sampler2d, sampler_cube,
    unknown,
};

std::string_view glsl_type_name(GlslType type);
int component_count(GlslType type);
bool is_matrix(GlslType type);
// The GL enum glslang's reflection reports (GL_FLOAT_VEC3, ...).
GlslType glsl_type_from_gl_enum(int gl_enum);

struct Value {
    GlslType type = GlslType::unknown;
    std::vector<double> data;
};

// Parses a constant given on the command line ("true", "0.5", "1,0.5,0") as `type`.
std::optional<Value> parse_value(std::string_view text, GlslType type);
std::string format_value(const Value& value);

// GL receives a uniform as fp32, int or uint: a component it cannot hold
// (NaN, infinity, beyond FLT_MAX; an int that is fractional or past INT_MAX; a
// negative uint) would reach the shader as something else, and the converting
// cast itself is undefined behaviour. The index of the first such component and
// why, or nullopt when GL takes every component as it is.
struct Unrepresentable {
    size_t index = 0;
    std::string why;
};
std::optional<Unrepresentable> unrepresentable_component(const Value& value);

}  // namespace glint
