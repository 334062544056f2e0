#include "diagnose/shader_fact_diagnosis.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scene/semantics.hpp"

namespace glint {
namespace {

enum class LightUniformRole { none, placement, colour };

LightUniformRole role_of(std::string_view semantic) {
    if (semantic == "Light Position" || semantic == "Light Direction") return LightUniformRole::placement;
    if (semantic == "Light Color") return LightUniformRole::colour;
    return LightUniformRole::none;
}

// The strongest role among semantics (an expression may name several).
LightUniformRole strongest(LightUniformRole a, LightUniformRole b) {
    if (a == LightUniformRole::placement || b == LightUniformRole::placement) return LightUniformRole::placement;
    return a == LightUniformRole::colour || b == LightUniformRole::colour ? LightUniformRole::colour : LightUniformRole::none;
}

LightUniformRole role_of(const UniformBinding& u) {
    if (u.semantic) return role_of(u.semantic->name);
    LightUniformRole r = LightUniformRole::none;
    if (u.expression)
        for (const Semantic* s : u.expression->semantics()) r = strongest(r, role_of(s->name));
    return r;
}

// A declared uniform glslang found inactive has no binding: what it would be bound to.
LightUniformRole role_unbound(const std::string& name, const BindOverrides& overrides, Convention convention) {
    if (const auto o = overrides.find(name); o != overrides.end()) {
        if (const Semantic* s = find_semantic(o->second)) return role_of(s->name);
        // An expression or a constant: read its words (a constant names no light).
        std::string lower = o->second;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (lower.find("light position") != std::string::npos || lower.find("light direction") != std::string::npos)
            return LightUniformRole::placement;
        return lower.find("light color") != std::string::npos ? LightUniformRole::colour : LightUniformRole::none;
    }
    const Semantic* s = default_semantic_for(name, convention);
    return s ? role_of(s->name) : LightUniformRole::none;
}

// "light.position" and "lights[0]" are parts of the declared `light` and `lights`.
std::string base_name(const std::string& reflected) { return reflected.substr(0, reflected.find_first_of(".[")); }

std::string quoted_list(const std::vector<std::string>& names) {
    std::string out;
    for (size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + fmt::format("`{}`", names[i]);
    return out;
}

}  // namespace

LightUniforms light_uniforms(const ShaderFacts& facts, const Binding& binding, const BindOverrides& overrides,
                             Convention convention) {
    LightUniforms out;
    if (binding.headlight()) return out;
    for (const auto& [name, value] : overrides)
        if (const Semantic* s = find_semantic(value); s && s->name == "Headlight Position") return out;
    for (const std::string& name : facts.declared_uniforms) {
        LightUniformRole role = LightUniformRole::none;
        bool bound = false;
        for (const UniformBinding& u : binding.uniforms)
            if (base_name(u.name) == name) {
                bound = true;
                role = strongest(role, role_of(u));
            }
        if (!bound) role = role_unbound(name, overrides, convention);
        if (role == LightUniformRole::placement) out.placement.push_back(name);
        if (role == LightUniformRole::colour) out.colour.push_back(name);
    }
    return out;
}

std::optional<Diagnosis> shader_fact_diagnosis(const ShaderFacts& facts, const LightUniforms& light,
                                               const std::string& vertex_file) {
    if (!facts.analysed) return std::nullopt;
    if (!facts.unwritten_varyings.empty()) {
        Diagnosis d;
        d.name = "varying-never-written";
        std::vector<std::string> names, where;
        for (const auto& v : facts.unwritten_varyings) {
            names.push_back(v.name);
            if (v.line > 0) where.push_back(fmt::format("`{}` at line {}", v.name, v.line));
        }
        const bool one = names.size() == 1;
        // The file's name, as the fix line gives it: the student knows where it lies (and a pin holds no checkout path).
        const std::string file = std::filesystem::path(vertex_file).filename().string();
        const std::string declared =
            where.empty() ? "" : one ? fmt::format(" ({}: declared at line {})", file, facts.unwritten_varyings[0].line)
                                     : fmt::format(" ({}: declared {})", file, fmt::join(where, ", "));
        d.description = fmt::format("{} {} never written in the vertex shader{}, so the fragment shader reads an "
                                    "undefined value",
                                    quoted_list(names), one ? "is" : "are", declared);
        d.advice = fmt::format("assign {} in main() of the vertex shader", one ? "it" : "them");
        return d;
    }
    // Only with a light uniform to name, none of which reaches the output: a
    // hard-coded light (no uniform at all) may well be what the colour depends on.
    if (!facts.output_written || light.placement.empty()) return std::nullopt;
    const auto reaches = [&](const std::vector<std::string>& names) {
        return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return facts.output_depends_on(n); });
    };
    if (reaches(light.placement) || reaches(light.colour)) return std::nullopt;
    Diagnosis d;
    d.name = "output-ignores-light";
    std::vector<std::string> all = light.placement;
    all.insert(all.end(), light.colour.begin(), light.colour.end());
    d.description = fmt::format("the colour the shader writes does not depend on the light at all: nothing computed "
                                "from {} reaches the output, so moving the light changes nothing",
                                quoted_list(all));
    d.advice = fmt::format("compute the light vector from {} and multiply the diffuse term by max(dot(N, L), 0.0) "
                           "in the colour you write",
                           quoted_list(light.placement));
    d.undone_by = {RepairEdit::add_factor};
    return d;
}

}  // namespace glint
