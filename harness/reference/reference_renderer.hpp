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
    DoubleImage exact;                         // GL's exact coverage: the winner's colour or the background

    int width() const { return exact.width; }
    int height() const { return exact.height; }
};

// The scene's geometry through the vertex transform and the rasteriser.
std::shared_ptr<const RasterResult> rasterise_scene(const Scene& scene, double coverage_margin);

// One formulation's colours for every candidate of `raster`.
ReferenceImage shade_reference(const Scene& scene, std::shared_ptr<const RasterResult> raster, const Formulation& f);

ReferenceImage render_reference(const Scene& scene, const Formulation& f = {}, double coverage_margin = 1.0 / 16.0);

}  // namespace glint
