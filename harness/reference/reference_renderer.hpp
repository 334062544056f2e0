#pragma once
// The CPU reference image of a scene. Rasterisation (coverage classes and
// candidates) depends only on the geometry, so it runs once per case; shading
// runs once per formulation on top of it (reference, accepted variants,
// diagnosed mistakes), so a partial pixel knows every value it may take.
#include <memory>
#include <vector>

#include "reference/formulation.hpp"
#include "reference/rasteriser.hpp"
#include "scene/scene.hpp"
#include "util/image.hpp"

namespace glint {

inline constexpr glm::dvec4 kBackground{0.0, 0.0, 0.0, 1.0};

struct ReferenceImage {
    std::shared_ptr<const RasterResult> raster;
    std::vector<glm::dvec4> candidate_colour;  // parallel to raster->candidates
    std::vector<uint8_t> candidate_undefined;  // UndefinedOp bits met while evaluating each candidate
    DoubleImage exact;                         // GL's exact coverage: the winner's colour or the background

    int width() const { return exact.width; }
    int height() const { return exact.height; }
};

// How far a correct fp32 evaluation of the model can land from the fp64
// reference, per candidate, in LSB of the shown (clamped) value: the largest
// deviation over a plain fp32 evaluation and a few with every input nudged by
// one ulp. NaN-free: an fp32 evaluation that meets an undefined operation the
// fp64 one does not gives the full range.
struct Conditioning {
    std::vector<float> spread;  // parallel to raster->candidates
    static constexpr float kIllConditioned = 127.5f;  // half the range: beyond judging
};

// The scene's geometry through the vertex transform and the rasteriser.
std::shared_ptr<const RasterResult> rasterise_scene(const Scene& scene, double coverage_margin);

// One formulation's colours for every candidate of `raster`.
ReferenceImage shade_reference(const Scene& scene, std::shared_ptr<const RasterResult> raster, const Formulation& f);

Conditioning estimate_conditioning(const Scene& scene, const ReferenceImage& reference, const Formulation& f);

ReferenceImage render_reference(const Scene& scene, const Formulation& f = {}, double coverage_margin = 1.0 / 16.0);

}  // namespace glint
