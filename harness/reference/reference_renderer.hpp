#pragma once
// The CPU reference image of a scene. Rasterisation (coverage classes and
// candidates) depends only on the geometry of the mesh, so it runs once per
// case; a formulation's geometry (reference/shading_samples.hpp) runs once
// per distinct geometry; composing the terms runs once per formulation
// (reference, accepted variants, diagnosed mistakes), so a partial pixel knows
// every value it may take.
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "reference/formulation.hpp"
#include "reference/rasteriser.hpp"
#include "reference/shading_samples.hpp"
#include "scene/scene.hpp"
#include "util/image.hpp"

namespace glint {

inline constexpr glm::dvec4 kBackground{0.0, 0.0, 0.0, 1.0};

struct ReferenceImage {
    std::shared_ptr<const RasterResult> raster;
    std::vector<glm::dvec3> candidate_colour;  // parallel to raster->candidates (opaque: alpha is 1)
    std::vector<uint8_t> candidate_undefined;  // UndefinedOp bits met while evaluating each candidate

    int width() const { return raster->coverage.width; }
    int height() const { return raster->coverage.height; }
};

// How far a correct fp32 evaluation of the model can land from the fp64
// reference, per candidate, in LSB of the shown (clamped) value: the largest
// deviation over a plain fp32 evaluation and a few with every input nudged by
// one ulp and the cosines by a few (other evaluation orders, pow's error).
// NaN-free: an fp32 evaluation that meets an undefined operation the fp64 one
// does not gives the full range.
struct Conditioning {
    std::vector<float> spread;  // parallel to raster->candidates; 0 where not estimated
    static constexpr float kIllConditioned = 127.5f;  // half the range: beyond judging
};

// GL's exact coverage: per pixel the winner's colour, or the background. Made
// only where a picture is wanted (report images, glint bless, the stored
// references' drift): judging reads the candidates, and at 512² this image
// would be 8 MB of fresh pages per formulation shaded.
DoubleImage exact_image(const ReferenceImage& reference);

// The scene's geometry through the vertex transform and the rasteriser.
std::shared_ptr<const RasterResult> rasterise_scene(const Scene& scene, double coverage_margin);

// One formulation's colours for every candidate of `raster`.
ReferenceImage shade_reference(const Scene& scene, std::shared_ptr<const RasterResult> raster, const Formulation& f);

// Several formulations over one rasterisation; formulations that share a
// geometry share its evaluation. `only`: shade just the candidates it marks
// (the others stay black), for comparisons restricted to a sample of pixels.
// `cache`: the case's vertex data, shared by every call that judges it.
std::vector<ReferenceImage> shade_references(const Scene& scene, std::shared_ptr<const RasterResult> raster,
                                             std::span<const Formulation> formulations,
                                             const std::vector<uint8_t>* only = nullptr,
                                             VertexCache<double>* cache = nullptr);

// The same, handing each formulation's image to `use` (its index, the image)
// as soon as it is shaded, so that only one is held at a time.
void for_each_shaded(const Scene& scene, const std::shared_ptr<const RasterResult>& raster,
                     std::span<const Formulation> formulations, const std::vector<uint8_t>* only,
                     const std::function<void(size_t, ReferenceImage&&)>& use, VertexCache<double>* cache = nullptr);

// The spread of each formulation (parallel to `references`), estimated only
// at the candidates `only` marks (all when null or empty).
std::vector<Conditioning> estimate_conditioning(const Scene& scene, std::span<const ReferenceImage> references,
                                                std::span<const Formulation> formulations,
                                                const std::vector<uint8_t>* only = nullptr);
Conditioning estimate_conditioning(const Scene& scene, const ReferenceImage& reference, const Formulation& f);

ReferenceImage render_reference(const Scene& scene, const Formulation& f = {}, double coverage_margin = 1.0 / 16.0);

}  // namespace glint
