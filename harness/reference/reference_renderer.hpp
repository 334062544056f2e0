#pragma once
// The CPU reference image of a scene: the vertex stage in double precision, the
// rasteriser's coverage classes and candidates, and the lighting model
// evaluated for every candidate, so a partial pixel knows every value it may take.
#include <vector>

#include "reference/lighting_model.hpp"
#include "reference/rasteriser.hpp"
#include "scene/scene.hpp"
#include "util/image.hpp"

namespace glint {

struct ReferenceImage {
    RasterResult raster;
    std::vector<glm::dvec4> candidate_colour;  // parallel to raster.candidates
    DoubleImage exact;                         // GL's exact coverage: winner's colour or the background

    int width() const { return exact.width; }
    int height() const { return exact.height; }
};

inline constexpr glm::dvec4 kBackground{0.0, 0.0, 0.0, 1.0};

ReferenceImage render_reference(const Scene& scene, const ModelVariant& variant = {}, double coverage_margin = 1.0 / 16.0);

}  // namespace glint
