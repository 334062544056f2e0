#include "scene/binding.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "util/error.hpp"

namespace glint {

bool Binding::binds(std::string_view semantic_name) const {
    return std::any_of(uniforms.begin(), uniforms.end(),
                       [&](const auto& u) { return u.semantic && u.semantic->name == semantic_name; });
}

bool Binding::needs(AttributeSemantic a) const {
    return std::any_of(attributes.begin(), attributes.end(), [&](const auto& b) { return b.semantic == a; });
}

BindOverrides parse_bind_flags(const std::vector<std::string>& flags) {
    BindOverrides out;
    for (const auto& flag : flags) {
        const auto eq = flag.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == flag.size())
            throw InputError(fmt::format("--bind {}: expected NAME=SEMANTIC or NAME=VALUE", flag));
        out[flag.substr(0, eq)] = flag.substr(eq + 1);
    }
    return out;
}

namespace {

std::string semantics_of_type(GlslType type, SemanticKind kind) {
    std::string list;
    for (const auto& s : all_semantics())
        if (s.type == type && s.kind == kind) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", s.name);
    return list.empty() ? "(none of this type)" : list;
}

// "weights[0]" is how GL names the first element of an array; the user writes
// "weights". Only a trailing subscript goes: "lights[0].color" is a member of
// one element of an array of structs and is bound by that name.
std::string base_name(const std::string& name) {
    if (name.empty() || name.back() != ']') return name;
    const auto bracket = name.rfind('[');
    return bracket == std::string::npos ? name : name.substr(0, bracket);
}

// An array of a basic type is one reflected uniform ("weights", size 3); GL sets
// each element by its own name, "weights[0]" ... "weights[2]".
std::vector<std::string> element_names(const ReflectedVariable& u) {
    if (u.array_size <= 1) return {u.name};
    std::vector<std::string> names;
    const std::string base = base_name(u.name);
    for (int i = 0; i < u.array_size; ++i) names.push_back(fmt::format("{}[{}]", base, i));
    return names;
}

const std::string* find_override(const BindOverrides& overrides, const std::string& name) {
    if (auto it = overrides.find(name); it != overrides.end()) return &it->second;
    if (auto it = overrides.find(base_name(name)); it != overrides.end()) return &it->second;
    return nullptr;
}

}  // namespace

Binding resolve_binding(const Reflection& reflection, const BindOverrides& overrides) {
    Binding binding;
    std::vector<std::string> problems;
    std::vector<std::string> used;

    for (const auto& u : reflection.uniforms) {
        if (u.type == GlslType::sampler2d || u.type == GlslType::sampler_cube) {
            binding.warnings.push_back(fmt::format("uniform {} ({}) is left at texture unit 0 with no texture bound",
                                                   u.name, glsl_type_name(u.type)));
            continue;
        }
        const std::vector<std::string> names = element_names(u);
        std::vector<std::string> unbound;
        for (const std::string& name : names) {
            UniformBinding b{name, u.type, nullptr, std::nullopt};
            const std::string* spec = find_override(overrides, name);
            const std::string key = overrides.find(name) != overrides.end() ? name : base_name(name);
            if (spec) used.push_back(key);
            if (spec) {
                if (const Semantic* s = find_semantic(*spec); s && s->kind == SemanticKind::uniform) {
                    b.semantic = s;
                } else if (auto v = parse_value(*spec, u.type)) {
                    b.constant = *v;
                } else {
                    problems.push_back(fmt::format("--bind {}={}: not a semantic, nor a {} constant; semantics of type {}: {}",
                                                   key, *spec, glsl_type_name(u.type), glsl_type_name(u.type),
                                                   semantics_of_type(u.type, SemanticKind::uniform)));
                    continue;
                }
            } else {
                b.semantic = default_semantic_for(base_name(name));
            }
            if (!b.semantic && !b.constant) {
                unbound.push_back(name);
                continue;
            }
            if (b.semantic && b.semantic->type != u.type) {
                problems.push_back(fmt::format("uniform {} is {} but \"{}\" is {}; semantics of type {}: {}", name,
                                               glsl_type_name(u.type), b.semantic->name, glsl_type_name(b.semantic->type),
                                               glsl_type_name(u.type), semantics_of_type(u.type, SemanticKind::uniform)));
                continue;
            }
            binding.uniforms.push_back(std::move(b));
        }
        if (names.size() > 1 && unbound.size() == names.size()) {
            const std::string base = base_name(u.name);
            problems.push_back(fmt::format("active uniform {} {}[{}] has no binding; use --bind {}=SEMANTIC for every "
                                           "element or --bind {}[i]=SEMANTIC for one, with one of: {}",
                                           glsl_type_name(u.type), base, names.size(), base, base,
                                           semantics_of_type(u.type, SemanticKind::uniform)));
            continue;
        }
        for (const std::string& name : unbound)
            problems.push_back(fmt::format("active uniform {} {} has no binding; use --bind {}=SEMANTIC with one of: {}",
                                           glsl_type_name(u.type), name, name,
                                           semantics_of_type(u.type, SemanticKind::uniform)));
    }

    for (const auto& a : reflection.attributes) {
        const std::string* spec = find_override(overrides, a.name);
        if (spec) used.push_back(a.name);
        const Semantic* s = spec ? find_semantic(*spec) : default_semantic_for(a.name);
        if (!s || s->kind != SemanticKind::attribute) {
            problems.push_back(fmt::format("active attribute {} {} has no binding; use --bind {}=SEMANTIC with one of: {}",
                                           glsl_type_name(a.type), a.name, a.name,
                                           semantics_of_type(GlslType::vec3, SemanticKind::attribute) + ", " +
                                               semantics_of_type(GlslType::vec2, SemanticKind::attribute)));
            continue;
        }
        // A vec4 position or a vec3 texture coordinate reads the generic value for
        // the missing components, as ShaderLabWeb's teapot does; other mismatches are errors.
        if (component_count(a.type) < component_count(s->type) || component_count(a.type) > 4) {
            problems.push_back(fmt::format("attribute {} is {} but \"{}\" provides {}", a.name,
                                           glsl_type_name(a.type), s->name, glsl_type_name(s->type)));
            continue;
        }
        binding.attributes.push_back({a.name, a.type, s->attribute});
    }

    for (const auto& [name, spec] : overrides)
        if (std::find(used.begin(), used.end(), name) == used.end())
            binding.warnings.push_back(fmt::format("--bind {}={}: the shader has no active variable {}", name, spec, name));

    if (!problems.empty()) {
        std::string message = "cannot bind the shader's inputs:";
        for (const auto& p : problems) message += "\n  " + p;
        throw InputError(message);
    }
    return binding;
}

LightSupport light_support(const Binding& binding) {
    const bool point = binding.binds("Light Position");
    const bool directional = binding.binds("Light Direction");
    if (point && directional) return LightSupport::both;
    if (point) return LightSupport::point;
    if (directional) return LightSupport::directional;
    return LightSupport::hard_coded;
}

bool supports(LightSupport support, LightType type) {
    switch (support) {
        case LightSupport::both: case LightSupport::hard_coded: return true;
        case LightSupport::point: return type == LightType::point;
        case LightSupport::directional: return type == LightType::directional;
    }
    return false;
}

std::vector<UniformValue> evaluate_uniforms(const Binding& binding, const Scene& scene) {
    std::vector<UniformValue> out;
    for (const auto& u : binding.uniforms) {
        if (u.constant) {
            out.push_back({u.name, *u.constant});
            continue;
        }
        if (auto v = u.semantic->evaluate(scene)) {
            out.push_back({u.name, std::move(*v)});
            continue;
        }
        const bool other_light = u.semantic->name == "Light Position" || u.semantic->name == "Light Direction";
        if (other_light) {
            out.push_back({u.name, Value{u.type, std::vector<double>(size_t(component_count(u.type)), 0.0)}});
            continue;
        }
        throw InputError(fmt::format("uniform {} is bound to \"{}\", which task {}'s scene does not define; "
                                     "bind it to a constant with --bind {}=VALUE",
                                     u.name, u.semantic->name, task_info(scene.task).name, u.name));
    }
    return out;
}

}  // namespace glint
