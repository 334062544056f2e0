#include "shader/glsl_value.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace glint {

std::string_view glsl_type_name(GlslType type) {
    switch (type) {
        case GlslType::float_: return "float";
        case GlslType::vec2: return "vec2";
        case GlslType::vec3: return "vec3";
        case GlslType::vec4: return "vec4";
        case GlslType::int_: return "int";
        case GlslType::ivec2: return "ivec2";
        case GlslType::ivec3: return "ivec3";
        case GlslType::ivec4: return "ivec4";
        case GlslType::uint_: return "uint";
        case GlslType::bool_: return "bool";
        case GlslType::bvec2: return "bvec2";
        case GlslType::bvec3: return "bvec3";
        case GlslType::bvec4: return "bvec4";
        case GlslType::mat2: return "mat2";
        case GlslType::mat3: return "mat3";
        case GlslType::mat4: return "mat4";
        case GlslType::sampler2d: return "sampler2D";
        case GlslType::sampler_cube: return "samplerCube";
        case GlslType::unknown: break;
    }
    return "unknown";
}

int component_count(GlslType type) {
    switch (type) {
        case GlslType::float_: case GlslType::int_: case GlslType::uint_: case GlslType::bool_:
        case GlslType::sampler2d: case GlslType::sampler_cube: return 1;
        case GlslType::vec2: case GlslType::ivec2: case GlslType::bvec2: return 2;
        case GlslType::vec3: case GlslType::ivec3: case GlslType::bvec3: return 3;
        case GlslType::vec4: case GlslType::ivec4: case GlslType::bvec4: case GlslType::mat2: return 4;
        case GlslType::mat3: return 9;
        case GlslType::mat4: return 16;
        case GlslType::unknown: break;
    }
    return 0;
}

bool is_matrix(GlslType type) { return type == GlslType::mat2 || type == GlslType::mat3 || type == GlslType::mat4; }

GlslType glsl_type_from_gl_enum(int e) {
    switch (e) {
        case 0x1406: return GlslType::float_;   // GL_FLOAT
        case 0x8B50: return GlslType::vec2;
        case 0x8B51: return GlslType::vec3;
        case 0x8B52: return GlslType::vec4;
        case 0x1404: return GlslType::int_;     // GL_INT
        case 0x8B53: return GlslType::ivec2;
        case 0x8B54: return GlslType::ivec3;
        case 0x8B55: return GlslType::ivec4;
        case 0x1405: return GlslType::uint_;    // GL_UNSIGNED_INT
        case 0x8B56: return GlslType::bool_;
        case 0x8B57: return GlslType::bvec2;
        case 0x8B58: return GlslType::bvec3;
        case 0x8B59: return GlslType::bvec4;
        case 0x8B5A: return GlslType::mat2;
        case 0x8B5B: return GlslType::mat3;
        case 0x8B5C: return GlslType::mat4;
        case 0x8B5E: return GlslType::sampler2d;
        case 0x8B60: return GlslType::sampler_cube;
        default: return GlslType::unknown;
    }
}

std::optional<Value> parse_value(std::string_view text, GlslType type) {
    Value value{type, {}};
    const bool boolean = type == GlslType::bool_ || type == GlslType::bvec2 || type == GlslType::bvec3 ||
                         type == GlslType::bvec4;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find(',', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view item = text.substr(start, end - start);
        while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
        while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
        if (boolean && (item == "true" || item == "false")) {
            value.data.push_back(item == "true" ? 1.0 : 0.0);
        } else {
            double d = 0.0;
            auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), d);
            if (ec != std::errc() || ptr != item.data() + item.size() || item.empty()) return std::nullopt;
            value.data.push_back(d);
        }
        start = end + 1;
    }
    const int n = component_count(type);
    if (n == 0) return std::nullopt;
    // A single number fills a vector (like GLSL's vec3(x)); a matrix needs all its entries.
    if (value.data.size() == 1 && n > 1 && !is_matrix(type)) value.data.assign(n, value.data[0]);
    if (static_cast<int>(value.data.size()) != n) return std::nullopt;
    return value;
}

std::optional<Unrepresentable> unrepresentable_component(const Value& value) {
    const GlslType t = value.type;
    const bool integer = t == GlslType::int_ || t == GlslType::ivec2 || t == GlslType::ivec3 || t == GlslType::ivec4;
    const bool boolean = t == GlslType::bool_ || t == GlslType::bvec2 || t == GlslType::bvec3 || t == GlslType::bvec4;
    for (size_t i = 0; i < value.data.size(); ++i) {
        const double d = value.data[i];
        if (!std::isfinite(d)) return Unrepresentable{i, fmt::format("{} is not a finite number", d)};
        if (t == GlslType::uint_) {
            if (d < 0 || d > double(std::numeric_limits<unsigned>::max()) || d != std::floor(d))
                return Unrepresentable{i, fmt::format("{:g} is not a uint (a whole number from 0 to 4294967295)", d)};
        } else if (integer || boolean) {
            // A bool is uploaded as an int too (any non-zero int is true).
            if (d < double(std::numeric_limits<int>::min()) || d > double(std::numeric_limits<int>::max()) ||
                (integer && d != std::floor(d)))
                return Unrepresentable{i, fmt::format("{:g} is not an int (a whole number from -2147483648 to "
                                                      "2147483647)", d)};
        } else if (std::fabs(d) > double(std::numeric_limits<float>::max())) {
            return Unrepresentable{i, fmt::format("{:g} is beyond a 32-bit float (at most 3.4e38), which is what GL "
                                                  "gives the shader", d)};
        }
    }
    return std::nullopt;
}

std::string format_value(const Value& value) {
    std::string out = value.data.size() > 1 ? "(" : "";
    for (size_t i = 0; i < value.data.size(); ++i) out += fmt::format("{}{:g}", i ? ", " : "", value.data[i]);
    return out + (value.data.size() > 1 ? ")" : "");
}

}  // namespace glint
