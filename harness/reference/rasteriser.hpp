#pragma once
// A double-precision rasteriser that follows GL's rules closely enough for its
// pixels to line up with llvmpipe's: homogeneous clipping, 8 sub-pixel bits,
// a top-left fill rule, pixel centres at half-integers, perspective-correct
// interpolation, depth LESS with 24-bit depth. Beyond the exact coverage it
// classifies each pixel as dEQP's rasterisation verifier does: full (one
// primitive certainly owns the sample), partial (a rasteriser within the
// coverage margin could give it to another primitive or to the background),
// none (certainly background). It knows nothing about lighting: clip positions
// in, per candidate the perspective-correct barycentric weights of the source
// triangle's vertices out, so a shading stage can interpolate anything.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "util/image.hpp"

namespace glint {

enum class Coverage : uint8_t { none, full, partial };

struct RasterInput {
    int width = 0;
    int height = 0;
    std::vector<glm::dvec4> clip;      // clip-space position per vertex
    std::vector<uint32_t> indices;     // three per triangle
    // Half-width of the band around each edge, in pixels, inside which coverage
    // counts as uncertain. 1/16 px is the coarsest sub-pixel grid GL ES permits.
    double coverage_margin = 1.0 / 16.0;
    // Pixels per tile of rows the scan works on (at least one row): the result
    // does not depend on it (RasteriserTest.TilingChangesNothing), only the
    // working set does, which must stay within the cache.
    size_t tile_pixels = 8192;
};

struct Candidate {
    uint32_t triangle = 0;      // index into RasterInput::indices / 3
    double depth = 0.0;         // window-space z in [0,1]
    glm::dvec3 weights{0.0};    // perspective-correct weights of the triangle's three vertices
};

struct RasterResult {
    int width = 0;
    int height = 0;
    Image<Coverage> coverage;
    // Per pixel p: candidates[first[p] .. first[p+1]). When has_winner[p], the
    // first one is the primitive GL's rules give the sample to.
    std::vector<uint32_t> first;
    std::vector<Candidate> candidates;
    std::vector<uint8_t> has_winner;
    std::vector<uint8_t> background_possible;  // the sample may also stay uncovered

    size_t pixel(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

RasterResult rasterise(const RasterInput& input);

// The pixels one primitive certainly owns, each with GL's winner: where a
// single value is expected, so where probes, fits and "was it drawn" checks
// can rest without a partial pixel's ambiguity. Row by row from the bottom,
// as callers' sums and strides depend on the order: f(x, y, pixel, candidate).
template <typename F>
void for_each_full_pixel(const RasterResult& r, F&& f) {
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const size_t p = r.pixel(x, y);
            if (r.coverage.at(x, y) != Coverage::full || !r.has_winner[p]) continue;
            f(x, y, p, r.first[p]);
        }
}

// GL's exact coverage only (no classification): for each pixel the triangle
// index that owns its centre, or -1. Used to check the rules against llvmpipe.
Image<int32_t> exact_coverage(const RasterInput& input);

}  // namespace glint
