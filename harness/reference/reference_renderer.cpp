#include "reference/reference_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "reference/shading_samples.hpp"
#include "util/unorm8.hpp"

namespace glint {
namespace {

// Formulations grouped by geometry (and stage): indices into the list, one group per distinct geometry.
std::vector<std::vector<size_t>> by_geometry(std::span<const Formulation> fs) {
    std::vector<std::vector<size_t>> groups;
    for (size_t i = 0; i < fs.size(); ++i) {
        auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) {
            return fs[g[0]].geometry == fs[i].geometry;
        });
        if (it == groups.end()) groups.push_back({i});
        else it->push_back(i);
    }
    return groups;
}

ReferenceImage to_image(std::shared_ptr<const RasterResult> raster, ShadingSamples<double>::Shaded&& shaded) {
    ReferenceImage ref;
    ref.raster = std::move(raster);
    ref.candidate_colour = std::move(shaded.colour);
    ref.candidate_undefined = std::move(shaded.undefined);
    return ref;
}

}  // namespace

DoubleImage exact_image(const ReferenceImage& ref) {
    const RasterResult& r = *ref.raster;
    DoubleImage exact(r.width, r.height, kBackground);
    for (size_t p = 0; p < exact.size(); ++p)
        if (r.has_winner[p]) exact.pixels[p] = glm::dvec4(ref.candidate_colour[r.first[p]], 1.0);
    return exact;
}

std::shared_ptr<const RasterResult> rasterise_scene(const Scene& scene, double coverage_margin) {
    const Mesh& mesh = *scene.mesh;
    const glm::dmat4 clip_from_object = scene.projection_matrix() * scene.view_matrix() * scene.model_matrix();
    RasterInput in;
    in.width = scene.width;
    in.height = scene.height;
    in.indices = mesh.indices;
    in.coverage_margin = coverage_margin;
    in.clip.reserve(mesh.vertex_count());
    for (const auto& p : mesh.positions) in.clip.push_back(clip_from_object * glm::dvec4(p, 1.0));
    return std::make_shared<const RasterResult>(rasterise(in));
}

void for_each_shaded(const Scene& scene, const std::shared_ptr<const RasterResult>& raster,
                     std::span<const Formulation> formulations, const std::vector<uint8_t>* only,
                     const std::function<void(size_t, ReferenceImage&&)>& use, VertexCache<double>* cache) {
    for (const auto& group : by_geometry(formulations)) {
        const ShadingSamples<double> samples(scene, *raster, formulations[group[0]], Jitter{}, only, cache);
        for (size_t i : group)
            use(i, to_image(raster, samples.shade(formulations[i].composition, only)));
    }
}

std::vector<ReferenceImage> shade_references(const Scene& scene, std::shared_ptr<const RasterResult> raster,
                                             std::span<const Formulation> formulations,
                                             const std::vector<uint8_t>* only, VertexCache<double>* cache) {
    std::vector<ReferenceImage> out(formulations.size());
    for_each_shaded(
        scene, raster, formulations, only, [&](size_t i, ReferenceImage&& ref) { out[i] = std::move(ref); }, cache);
    return out;
}

ReferenceImage shade_reference(const Scene& scene, std::shared_ptr<const RasterResult> raster, const Formulation& f) {
    return std::move(shade_references(scene, std::move(raster), std::span(&f, 1))[0]);
}

std::vector<Conditioning> estimate_conditioning(const Scene& scene, std::span<const ReferenceImage> references,
                                                std::span<const Formulation> formulations,
                                                const std::vector<uint8_t>* only) {
    constexpr unsigned kPerturbations = 4;  // plus the plain fp32 evaluation
    std::vector<Conditioning> out(formulations.size());
    if (formulations.empty()) return out;
    const RasterResult& r = *references[0].raster;
    const bool masked = only && !only->empty();
    for (auto& c : out) c.spread.assign(r.candidates.size(), 0.0f);
    for (const auto& group : by_geometry(formulations)) {
        for (unsigned k = 0; k <= kPerturbations; ++k) {
            const ShadingSamples<float> samples(scene, r, formulations[group[0]], Jitter{k}, only);
            for (size_t f : group) {
                const auto shaded = samples.shade(formulations[f].composition, only);
                const ReferenceImage& ref = references[f];
                std::vector<float>& spread = out[f].spread;
                for (size_t i = 0; i < r.candidates.size(); ++i) {
                    if (masked && !(*only)[i]) continue;
                    const glm::vec3& c = shaded.colour[i];
                    const glm::dvec3& expected = ref.candidate_colour[i];
                    float worst = 0.0f;
                    for (int ch = 0; ch < 3; ++ch) {
                        const bool fp32_nan = std::isnan(c[ch]), fp64_nan = std::isnan(expected[ch]);
                        const double d = fp32_nan != fp64_nan ? 255.0 : std::abs(on_screen(c[ch]) - on_screen(expected[ch]));
                        worst = std::max(worst, fp32_nan && fp64_nan ? 0.0f : float(d));
                    }
                    spread[i] = std::max(spread[i], worst);
                }
            }
        }
    }
    return out;
}

Conditioning estimate_conditioning(const Scene& scene, const ReferenceImage& reference, const Formulation& f) {
    return std::move(estimate_conditioning(scene, std::span(&reference, 1), std::span(&f, 1))[0]);
}

ReferenceImage render_reference(const Scene& scene, const Formulation& f, double coverage_margin) {
    return shade_reference(scene, rasterise_scene(scene, coverage_margin), f);
}

}  // namespace glint
