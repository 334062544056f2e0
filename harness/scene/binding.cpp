#include "scene/binding.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "util/error.hpp"
#include "util/printable.hpp"

namespace glint {

bool Binding::binds(std::string_view semantic_name) const {
    return std::any_of(uniforms.begin(), uniforms.end(), [&](const auto& u) {
        if (u.semantic && u.semantic->name == semantic_name) return true;
        if (!u.expression) return false;
        const auto used = u.expression->semantics();
        return std::any_of(used.begin(), used.end(), [&](const Semantic* s) { return s->name == semantic_name; });
    });
}

bool Binding::binds(LightRole role) const {
    return std::any_of(uniforms.begin(), uniforms.end(), [&](const auto& u) {
        if (u.semantic && light_role(*u.semantic) == role) return true;
        if (!u.expression) return false;
        const auto used = u.expression->semantics();
        return std::any_of(used.begin(), used.end(), [&](const Semantic* s) { return light_role(*s) == role; });
    });
}

std::string Binding::cannot_check_reason() const {
    if (unbound_samplers.empty()) return "";
    std::string names, flags;
    for (const auto& s : unbound_samplers) {
        names += fmt::format("{}{}", names.empty() ? "" : ", ", s);
        flags += fmt::format("{}--bind {}=1,1,1", flags.empty() ? "" : " ", s);
    }
    return fmt::format("the shader samples {} {}, which no --bind gives a texture, so its image depends on data glint "
                       "does not have; bind a 1x1 constant texture with {} (white makes a diffuse map plain "
                       "lighting; the reference does not see the texture)",
                       unbound_samplers.size() == 1 ? "texture" : "textures", names, flags);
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
        if (s.kind == kind && (kind == SemanticKind::uniform ? provides(s, type) : s.type == type))
            list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", s.name);
    return list.empty() ? "(none of this type)" : list;
}

// What a sampler can take as its texel: a colour, or a float as a grey.
bool is_colour(const Semantic& s) {
    return s.kind == SemanticKind::uniform &&
           (s.type == GlslType::float_ || (s.type == GlslType::vec3 && s.name.ends_with("Color")));
}

std::string colour_semantics() {
    std::string list;
    for (const auto& s : all_semantics())
        if (is_colour(s)) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", s.name);
    return list;
}

bool is_sampler(GlslType t) { return t == GlslType::sampler2d || t == GlslType::sampler_cube; }

// --bind SAMPLER=R,G,B[,A] with each channel in 0..1.
std::optional<std::array<double, 4>> texture_colour(const std::string& spec) {
    std::optional<Value> v = parse_value(spec, GlslType::vec4);
    if (!v || std::count(spec.begin(), spec.end(), ',') < 2) {
        v = parse_value(spec, GlslType::vec3);
        if (!v || std::count(spec.begin(), spec.end(), ',') != 2) return std::nullopt;
        v->data.push_back(1.0);
    }
    std::array<double, 4> rgba{};
    for (size_t i = 0; i < 4; ++i) {
        if (!(v->data[i] >= 0.0 && v->data[i] <= 1.0)) return std::nullopt;
        rgba[i] = v->data[i];
    }
    return rgba;
}

// The uniform type an expression's result fills, or why it does not.
std::optional<std::string> expression_mismatch(const BindExpression& e, GlslType type) {
    const int n = e.size();
    if (e.matrix()) {
        if ((n == 9 && type == GlslType::mat3) || (n == 16 && type == GlslType::mat4)) return std::nullopt;
        return fmt::format("gives a mat{} for a {} uniform", n == 9 ? 3 : 4, glsl_type_name(type));
    }
    const bool fits = (n == 1 && type == GlslType::float_) || (n == 2 && type == GlslType::vec2) ||
                      (n == 3 && type == GlslType::vec3) || (n == 4 && type == GlslType::vec4) ||
                      (n == 3 && type == GlslType::vec4 && e.vec4_w()) ||
                      (n == 4 && type == GlslType::vec3 && e.transformed_point());  // the product's xyz
    if (fits) return std::nullopt;
    if (n == 3 && type == GlslType::vec4)
        return std::string("gives a vec3 whose w is not known: its vector semantics are not all points (w = 1), "
                           "directions (w = 0) or colours (alpha 1)");
    return fmt::format("gives a {} for a {} uniform", n == 1 ? "float" : fmt::format("vec{}", n), glsl_type_name(type));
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

// The constant's text with a caret under its `index`th comma-separated item
// (one item fills a whole vector, so a larger index is the first item).
std::string caret_under_item(std::string_view spec, size_t index) {
    size_t start = 0;
    for (size_t k = 0; k < index; ++k) {
        const size_t comma = spec.find(',', start);
        if (comma == std::string_view::npos) {
            start = 0;
            break;
        }
        start = comma + 1;
    }
    while (start < spec.size() && spec[start] == ' ') ++start;
    return fmt::format("\n    {}\n    {}^", printable(spec), std::string(printable_columns(spec, start), ' '));
}

const std::string* find_override(const BindOverrides& overrides, const std::string& name) {
    if (auto it = overrides.find(name); it != overrides.end()) return &it->second;
    if (auto it = overrides.find(base_name(name)); it != overrides.end()) return &it->second;
    return nullptr;
}

}  // namespace

namespace {

// The declared uniforms glslang finds inactive whose binding (a --bind, or the
// default for the name) is a light semantic.
std::vector<Binding::InactiveLightInput> inactive_light_inputs(const Reflection& reflection,
                                                               const BindOverrides& overrides, Convention convention,
                                                               const std::vector<std::string>& declared) {
    std::vector<Binding::InactiveLightInput> out;
    for (const std::string& name : declared) {
        const bool active = std::any_of(reflection.uniforms.begin(), reflection.uniforms.end(),
                                        [&](const ReflectedVariable& u) { return base_name(u.name) == name; });
        const bool listed = std::any_of(out.begin(), out.end(), [&](const auto& i) { return i.name == name; });
        if (active || listed) continue;
        const Semantic* s = nullptr;
        if (auto it = overrides.find(name); it != overrides.end()) {
            s = find_semantic(it->second);
            if (!s) {  // an expression: its light semantic, if any
                try {
                    for (const Semantic* e : BindExpression::parse(it->second, name).semantics())
                        if (light_role(*e) != LightRole::none) s = e;
                } catch (const InputError&) {
                }
            }
        } else {
            s = default_semantic_for(name, convention);
        }
        if (s && light_role(*s) != LightRole::none) out.push_back({name, light_role(*s)});
    }
    return out;
}

// --bind light=Light or --bind lights[0]=Light: the struct (or one element of
// an array of structs) is the case's light, member by member, by the members'
// names; the array's other elements are off (every member 0, false).
struct LightMember {
    std::string_view member;
    std::string_view semantic;  // empty: true for the bound element (an "enabled" flag)
};
constexpr std::array kLightMembers{
    LightMember{"position", "Light Position"},   LightMember{"pos", "Light Position"},
    LightMember{"lightPosition", "Light Position"}, LightMember{"location", "Light Position"},
    LightMember{"direction", "Light Direction"}, LightMember{"dir", "Light Direction"},
    LightMember{"lightDirection", "Light Direction"},
    LightMember{"color", "Light Color"},         LightMember{"colour", "Light Color"},
    LightMember{"lightColor", "Light Color"},    LightMember{"intensity", "Light Color"},
    // LearnOpenGL's light.ambient/diffuse/specular: the handout's one light colour serves every term.
    LightMember{"ambient", "Light Color"},       LightMember{"diffuse", "Light Color"},
    LightMember{"specular", "Light Color"},
    LightMember{"isDirectional", "Directional Light?"}, LightMember{"directional", "Directional Light?"},
    LightMember{"isPoint", "Point Light?"},
    LightMember{"enabled", ""}, LightMember{"on", ""}, LightMember{"active", ""}, LightMember{"isOn", ""},
};

struct StructMember {
    const Semantic* semantic = nullptr;
    std::optional<Value> constant;
    std::string key;      // the --bind that made it
    std::string problem;  // a member the light has no name for
};

bool is_light_group(const std::string& spec) {
    return spec.size() == 5 && std::equal(spec.begin(), spec.end(), "light", [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(a)) == b;
           });
}

std::optional<StructMember> struct_member(const BindOverrides& overrides, const std::string& name, GlslType type) {
    const size_t dot = name.find('.');
    if (dot == std::string::npos) return std::nullopt;
    const std::string owner = name.substr(0, dot), member = name.substr(dot + 1);
    const Value off{type, std::vector<double>(size_t(component_count(type)), 0.0)};
    if (auto it = overrides.find(owner); it != overrides.end() && is_light_group(it->second)) {
        for (const auto& m : kLightMembers) {
            if (m.member != member) continue;
            if (m.semantic.empty()) {
                if (type != GlslType::bool_ && type != GlslType::int_ && type != GlslType::float_) break;
                return StructMember{nullptr, Value{type, {1.0}}, owner, ""};
            }
            return StructMember{find_semantic(m.semantic), std::nullopt, owner, ""};
        }
        std::string known;
        for (const auto& m : kLightMembers) known += fmt::format("{}{}", known.empty() ? "" : ", ", m.member);
        return StructMember{nullptr, std::nullopt, owner,
                            fmt::format("--bind {}=Light: member {} ({}) has no light quantity by its name (known: "
                                        "{}); bind it with --bind {}=SEMANTIC or VALUE",
                                        owner, member, glsl_type_name(type), known, name)};
    }
    // Another element of an array one of whose elements is the light: off.
    if (owner.empty() || owner.back() != ']') return std::nullopt;
    const std::string array = base_name(owner);
    for (const auto& [key, spec] : overrides)
        if (is_light_group(spec) && key != owner && base_name(key) == array && key.back() == ']')
            return StructMember{nullptr, off, key, ""};
    return std::nullopt;
}

// --bind ATTR=VALUE or ATTR=SEMANTIC for an attribute no mesh array feeds: GL's
// generic attribute is a float vec4, so only float attributes of up to four
// components take it; `problem` says why not otherwise.
std::optional<AttributeBinding> constant_attribute(const ReflectedVariable& a, const std::string& spec,
                                                   std::string& problem) {
    const std::string label = fmt::format("--bind {}={}", a.name, spec);
    const bool float_vector =
        a.type == GlslType::float_ || a.type == GlslType::vec2 || a.type == GlslType::vec3 || a.type == GlslType::vec4;
    if (!float_vector) {
        const bool integer = a.type == GlslType::int_ || a.type == GlslType::ivec2 || a.type == GlslType::ivec3 ||
                             a.type == GlslType::ivec4 || a.type == GlslType::uint_;
        problem = fmt::format(
            "{}: attribute {} is {}; a constant or semantic attribute is set with glVertexAttrib4f, which feeds only "
            "float, vec2, vec3 and vec4 attributes{}",
            label, a.name, glsl_type_name(a.type),
            integer ? " (an integer attribute would need glVertexAttribI4i, which ShaderLabWeb never calls)"
            : is_matrix(a.type) ? " (a matrix attribute takes one generic value per column)"
                                : "");
        return std::nullopt;
    }
    AttributeBinding b{a.name, a.type, AttributeSemantic::constant, {0.0, 0.0, 0.0, 1.0}, nullptr};
    if (const Semantic* s = find_semantic(spec)) {
        if (s->kind == SemanticKind::uniform && is_colour(*s)) {
            b.colour = s;
            return b;
        }
        problem = fmt::format("{}: \"{}\" is a {} {} semantic; an attribute no mesh provides takes a colour semantic "
                              "({}) or a float one (a grey), or a constant R,G,B[,A]",
                              label, s->name, glsl_type_name(s->type),
                              s->kind == SemanticKind::uniform ? "uniform" : "attribute", colour_semantics());
        return std::nullopt;
    }
    // 1 to 4 numbers; those not given take the generic value's defaults (0, 0, 0, 1).
    const size_t n = size_t(std::count(spec.begin(), spec.end(), ',')) + 1;
    static constexpr GlslType kTypes[] = {GlslType::float_, GlslType::vec2, GlslType::vec3, GlslType::vec4};
    std::optional<Value> v = n <= 4 ? parse_value(spec, kTypes[n - 1]) : std::nullopt;
    const size_t needed = size_t(component_count(a.type));
    if (!v || v->data.size() != n) {
        problem = fmt::format("{}: not a semantic nor a constant; attribute {} ({}) takes a constant of 1 to 4 numbers "
                              "(R,G,B: w = 1) or a colour semantic: {}",
                              label, a.name, glsl_type_name(a.type), colour_semantics());
        return std::nullopt;
    }
    if (n < needed && !(a.type == GlslType::vec4 && n == 3)) {
        problem = fmt::format("{}: attribute {} is {} but the constant has {} component{}", label, a.name,
                              glsl_type_name(a.type), n, n == 1 ? "" : "s");
        return std::nullopt;
    }
    if (const auto bad = unrepresentable_component(*v)) {
        problem = fmt::format("{}: attribute {} is {}, and {}{}", label, a.name, glsl_type_name(a.type), bad->why,
                              caret_under_item(spec, bad->index));
        return std::nullopt;
    }
    for (size_t i = 0; i < n; ++i) b.value[i] = v->data[i];
    return b;
}

}  // namespace

Binding resolve_binding(const Reflection& reflection, const BindOverrides& overrides, Convention convention,
                        const std::vector<std::string>& declared_uniforms) {
    Binding binding;
    binding.inactive_light_inputs = inactive_light_inputs(reflection, overrides, convention, declared_uniforms);
    std::vector<std::string> problems;
    std::vector<std::string> used;

    for (const auto& u : reflection.uniforms) {
        if (is_sampler(u.type)) {
            const std::string* spec = find_override(overrides, u.name);
            if (!spec) {
                binding.unbound_samplers.push_back(base_name(u.name));
                continue;
            }
            const std::string key = overrides.find(u.name) != overrides.end() ? u.name : base_name(u.name);
            used.push_back(key);
            const Semantic* colour = find_semantic(*spec);
            if (const auto rgba = texture_colour(*spec))
                binding.textures.push_back({u.name, u.type, *rgba, nullptr});
            else if (colour && colour->kind == SemanticKind::uniform &&
                     is_colour(*colour))
                binding.textures.push_back({u.name, u.type, {1.0, 1.0, 1.0, 1.0}, colour});
            else
                problems.push_back(fmt::format("--bind {}={}: a sampler takes the colour of a 1x1 texture, R,G,B or "
                                               "R,G,B,A with each channel in 0..1 (e.g. --bind {}=1,1,1), or a "
                                               "colour semantic (e.g. --bind {}=\"Object Color\")",
                                               key, *spec, key, key));
            continue;
        }
        const std::vector<std::string> names = element_names(u);
        std::vector<std::string> unbound;
        for (const std::string& name : names) {
            UniformBinding b{name, u.type, nullptr, nullptr, std::nullopt};
            const std::string* spec = find_override(overrides, name);
            const std::string key = overrides.find(name) != overrides.end() ? name : base_name(name);
            if (spec) used.push_back(key);
            const std::optional<StructMember> member = spec ? std::nullopt : struct_member(overrides, name, u.type);
            if (member) {
                used.push_back(member->key);
                if (!member->problem.empty()) {
                    problems.push_back(member->problem);
                    continue;
                }
                b.semantic = member->semantic;
                b.constant = member->constant;
            } else if (spec) {
                if (const Semantic* s = find_semantic(*spec); s && s->kind == SemanticKind::uniform) {
                    b.semantic = s;
                } else if (auto v = parse_value(*spec, u.type)) {
                    if (const auto bad = unrepresentable_component(*v)) {
                        problems.push_back(fmt::format("--bind {}={}: uniform {} is {}, and {}{}", key, *spec, name,
                                                       glsl_type_name(u.type), bad->why,
                                                       caret_under_item(*spec, bad->index)));
                        continue;
                    }
                    b.constant = *v;
                } else {
                    // Not a name nor a constant: an expression of semantics, or a mistake it points at.
                    const std::string label = fmt::format("--bind {}={}", key, *spec);
                    try {
                        auto e = std::make_shared<const BindExpression>(BindExpression::parse(*spec, label));
                        if (auto why = expression_mismatch(*e, u.type)) {
                            problems.push_back(fmt::format("{}: uniform {} is {}, but the expression {}", label, name,
                                                           glsl_type_name(u.type), *why));
                            continue;
                        }
                        b.expression = std::move(e);
                    } catch (const InputError& e) {
                        problems.push_back(fmt::format("{}\n  (not a semantic, nor a {} constant, nor an expression; "
                                                       "semantics of type {}: {})",
                                                       e.what(), glsl_type_name(u.type), glsl_type_name(u.type),
                                                       semantics_of_type(u.type, SemanticKind::uniform)));
                        continue;
                    }
                }
            } else {
                b.semantic = default_semantic_for(base_name(name), convention);
                b.by_name = b.semantic != nullptr;
            }
            if (!b.semantic && !b.constant && !b.expression) {
                unbound.push_back(name);
                continue;
            }
            if (b.semantic && !provides(*b.semantic, u.type)) {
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
        for (const std::string& name : unbound) {
            const size_t dot = name.find('.');
            const std::string light_struct =
                dot == std::string::npos ? ""
                                         : fmt::format(" (or, where {} is a light, --bind {}=Light for all its members)",
                                                       name.substr(0, dot), name.substr(0, dot));
            problems.push_back(fmt::format("active uniform {} {} has no binding; use --bind {}=SEMANTIC with one of: {}{}",
                                           glsl_type_name(u.type), name, name,
                                           semantics_of_type(u.type, SemanticKind::uniform), light_struct));
        }
    }

    for (const auto& a : reflection.attributes) {
        const std::string* spec = find_override(overrides, a.name);
        if (spec) used.push_back(a.name);
        const Semantic* s = spec ? find_semantic(*spec) : default_semantic_for(a.name, convention);
        if (spec && (!s || s->kind != SemanticKind::attribute)) {
            // Not a mesh array: a constant or a semantic every vertex reads.
            std::string problem;
            if (auto c = constant_attribute(a, *spec, problem)) binding.attributes.push_back(std::move(*c));
            else problems.push_back(problem);
            continue;
        }
        if (!s || s->kind != SemanticKind::attribute) {
            problems.push_back(fmt::format("active attribute {} {} has no binding; use --bind {}=SEMANTIC with one of: {}; "
                                           "or, for an attribute no mesh provides (a vertex colour), a constant "
                                           "--bind {}=R,G,B or a colour semantic --bind {}=\"Object Color\"",
                                           glsl_type_name(a.type), a.name, a.name,
                                           semantics_of_type(GlslType::vec3, SemanticKind::attribute) + ", " +
                                               semantics_of_type(GlslType::vec2, SemanticKind::attribute),
                                           a.name, a.name));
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
    if (binding.headlight()) return LightSupport::headlight;
    const bool point = binding.binds(LightRole::point);
    const bool directional = binding.binds(LightRole::directional);
    if (binding.binds(LightRole::light_type) || (point && directional)) return LightSupport::both;
    if (point) return LightSupport::point;
    if (directional) return LightSupport::directional;
    return LightSupport::hard_coded;
}

bool supports(LightSupport support, LightType type) {
    switch (support) {
        case LightSupport::both: case LightSupport::hard_coded: case LightSupport::headlight: return true;
        case LightSupport::point: return type == LightType::point;
        case LightSupport::directional: return type == LightType::directional;
    }
    return false;
}

std::string inactive_light_warning(const Binding& binding, LightType type) {
    const LightRole wanted = type == LightType::point ? LightRole::point : LightRole::directional;
    std::string names;
    for (const auto& i : binding.inactive_light_inputs)
        if (i.role == wanted || i.role == LightRole::light_type)
            names += fmt::format("{}{}", names.empty() ? "" : ", ", i.name);
    if (names.empty()) return "";
    return fmt::format("the shader declares {} but never reads {}: glslang finds {} inactive, so a {} light cannot reach "
                       "its lighting",
                       names, names.find(',') == std::string::npos ? "it" : "them",
                       names.find(',') == std::string::npos ? "it" : "them",
                       type == LightType::point ? "point" : "directional");
}

namespace {

std::optional<Value> evaluate_one(const UniformBinding& u, const Scene& scene) {
    if (u.constant) return u.constant;
    if (u.semantic) return evaluate_as(*u.semantic, u.type, scene);
    std::optional<std::vector<double>> v = u.expression->evaluate(scene);
    if (!v) return std::nullopt;
    if (u.type == GlslType::vec4 && v->size() == 3) v->push_back(*u.expression->vec4_w());
    if (u.type == GlslType::vec3 && v->size() == 4) v->resize(3);
    return Value{u.type, std::move(*v)};
}

// What the binding names, for messages: "Specular" or the expression's text.
std::string bound_to(const UniformBinding& u) {
    return u.semantic ? fmt::format("\"{}\"", u.semantic->name) : fmt::format("\"{}\"", u.expression->text());
}

// The scene lacks it only because its light is the other kind.
bool other_light_only(const UniformBinding& u, const Scene& scene) {
    std::vector<const Semantic*> used = u.semantic ? std::vector<const Semantic*>{u.semantic} : u.expression->semantics();
    return std::all_of(used.begin(), used.end(), [&](const Semantic* s) {
        const LightRole role = light_role(*s);
        return s->evaluate(scene) || role == LightRole::point || role == LightRole::directional;
    });
}

}  // namespace

std::vector<UniformValue> evaluate_uniforms(const Binding& binding, const Scene& scene, std::vector<std::string>* warnings) {
    std::vector<UniformValue> out;
    std::string zeroed;
    for (const auto& u : binding.uniforms) {
        if (auto v = evaluate_one(u, scene)) {
            // An expression's product can overflow what its factors do not
            // (1e38*Light Position); GL would hand the shader infinity and the
            // FAIL would be blamed on the shader.
            if (const auto bad = unrepresentable_component(*v)) {
                const std::string text =
                    u.expression ? u.expression->text() : std::string(u.semantic ? u.semantic->name : "");
                throw InputError(fmt::format(
                    "uniform {} ({}) is {} in this case's scene: component {} {}; nothing was judged\n    {}\n    {}",
                    u.name, glsl_type_name(u.type), format_value(*v), bad->index, bad->why, printable(text),
                    std::string(std::max<size_t>(1, printable_columns(text, text.size())), '^')));
            }
            out.push_back({u.name, std::move(*v)});
            continue;
        }
        const Value zero{u.type, std::vector<double>(size_t(component_count(u.type)), 0.0)};
        if (other_light_only(u, scene)) {
            out.push_back({u.name, zero});
            continue;
        }
        if (u.by_name) {
            out.push_back({u.name, zero});
            zeroed += fmt::format("{}{} ({})", zeroed.empty() ? "" : ", ", u.name, u.semantic->name);
            continue;
        }
        throw InputError(fmt::format("uniform {} is bound to {}, which task {}'s scene does not define; "
                                     "bind it to a constant with --bind {}=VALUE",
                                     u.name, bound_to(u), task_info(scene.task).name, u.name));
    }
    for (const auto& t : binding.textures) {
        if (!t.semantic) continue;
        std::optional<Value> v = t.semantic->evaluate(scene);
        if (!v) {
            throw InputError(fmt::format("sampler {} is bound to \"{}\", which task {}'s scene does not define; "
                                         "bind it to a constant colour with --bind {}=R,G,B",
                                         t.name, t.semantic->name, task_info(scene.task).name, t.name));
        }
        std::vector<double> rgba = v->data.size() == 1 ? std::vector<double>(3, v->data[0]) : v->data;
        rgba.resize(4, 1.0);
        out.push_back({t.name, Value{GlslType::vec4, std::move(rgba)}, true});
    }
    for (const auto& a : binding.attributes) {
        if (a.semantic != AttributeSemantic::constant || !a.colour) continue;
        std::optional<Value> v = a.colour->evaluate(scene);
        if (!v) {
            throw InputError(fmt::format("attribute {} is bound to \"{}\", which task {}'s scene does not define; "
                                         "bind it to a constant with --bind {}=R,G,B",
                                         a.name, a.colour->name, task_info(scene.task).name, a.name));
        }
        // A float semantic is a grey, as for a sampler; alpha 1.
        std::vector<double> rgba = v->data.size() == 1 ? std::vector<double>(3, v->data[0]) : v->data;
        rgba.resize(4, 1.0);
        out.push_back({a.name, Value{GlslType::vec4, std::move(rgba)}, false, true});
    }
    if (warnings && !zeroed.empty())
        warnings->push_back(fmt::format("task {} does not define {}: left at 0, as ShaderLabWeb leaves a uniform "
                                        "nothing is attached to",
                                        task_info(scene.task).name, zeroed));
    return out;
}

std::array<double, 4> attribute_value(const AttributeBinding& attribute, const std::vector<UniformValue>& uniforms) {
    for (const auto& u : uniforms)
        if (u.attribute && u.name == attribute.name && u.value.data.size() == 4)
            return {u.value.data[0], u.value.data[1], u.value.data[2], u.value.data[3]};
    return attribute.value;
}

}  // namespace glint
