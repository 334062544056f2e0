#include "run/inert_samplers.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include <fmt/format.h>

namespace glint {
namespace {

// The probe colours: white (what the inert texture then is), black with alpha
// 0, and a colour with no two channels alike, so that no single channel or
// comparison against 0 or 1 hides a dependence.
constexpr std::array<std::array<double, 4>, 3> kProbes{{
    {1.0, 1.0, 1.0, 1.0},
    {0.0, 0.0, 0.0, 0.0},
    {0.25, 0.5, 0.75, 0.375},
}};

// NaN differs from itself as a float, not as bits: bits are what "cannot change" means.
template <typename Pixels>
bool same_bits(const Pixels& a, const Pixels& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

bool same_image(const GlRenderer::Output& a, const GlRenderer::Output& b) {
    return same_bits(a.raw.pixels, b.raw.pixels) && same_bits(a.drawn.pixels, b.drawn.pixels) &&
           same_bits(a.model_pass.pixels, b.model_pass.pixels);
}

}  // namespace

bool bind_inert_samplers(ShaderUnderTest& shader, const std::vector<const CaseFile*>& cases, GlRenderer& renderer,
                         const RunOptions& options) {
    Binding& binding = shader.binding;
    if (binding.unbound_samplers.empty() || !shader.program || !shader.program->ok()) return false;
    // The samplers as GL names them (an array's elements each), with their types.
    std::vector<TextureBinding> unbound;
    for (const auto& u : shader.validation.reflection.uniforms) {
        if (u.type != GlslType::sampler2d && u.type != GlslType::sampler_cube) continue;
        const bool bound = std::any_of(binding.textures.begin(), binding.textures.end(),
                                       [&](const TextureBinding& t) { return t.name == u.name; });
        if (!bound) unbound.push_back({u.name, u.type, {1.0, 1.0, 1.0, 1.0}, nullptr});
    }
    if (unbound.empty()) return false;
    size_t drawn = 0;
    try {
        for (const CaseFile* c : cases) {
            if (!supports(light_support(binding), c->scene.light.type)) continue;
            if (c->mesh.needs_mesh_dir() && options.mesh_dir.empty()) continue;
            const Scene scene = build_scene_for(shader, *c, options.mesh_dir);
            const std::vector<UniformValue> uniforms = evaluate_uniforms(binding, scene);
            std::optional<GlRenderer::Output> first;
            for (const auto& rgba : kProbes) {
                Binding probe = binding;
                for (TextureBinding t : unbound) {
                    t.rgba = rgba;
                    probe.textures.push_back(t);
                }
                GlRenderer::Output out = renderer.render(*shader.program, probe, uniforms, scene.mesh, scene.width, scene.height);
                if (!first) {
                    first = std::move(out);
                } else if (!same_image(*first, out)) {
                    return false;
                }
            }
            ++drawn;
        }
    } catch (const std::exception&) {
        return false;  // the case's own run reports what went wrong
    }
    if (drawn == 0) return false;
    std::string names;
    for (const auto& s : binding.unbound_samplers) names += fmt::format("{}{}", names.empty() ? "" : ", ", s);
    binding.warnings.push_back(fmt::format(
        "the shader samples {} but no case's image changes with {} (drawn with white, black and a third colour "
        "alike, in all {} cases it takes): bound to an inert 1x1 white texture",
        names, binding.unbound_samplers.size() == 1 ? "it" : "them", drawn));
    binding.textures.insert(binding.textures.end(), unbound.begin(), unbound.end());
    binding.unbound_samplers.clear();
    return true;
}

}  // namespace glint
