#pragma once
// From the raw RGBA32F render to what a student sees in ShaderLabWeb: its
// RGBA8 canvas after the Model pass, the R2T copy and the output quad.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "util/image.hpp"
#include "util/unorm8.hpp"

namespace glint {

struct RawAnomalies {
    size_t negative = 0;      // a colour channel below 0 (clamped away on screen)
    size_t above_one = 0;     // a colour channel above 1
    size_t nan = 0;
    size_t inf = 0;
    size_t alpha_not_one = 0; // ShaderLabWeb multiplies by alpha in each of its three passes
    bool any() const { return negative || above_one || nan || inf || alpha_not_one; }
};

RawAnomalies scan_raw(const FloatImage& raw);

// What the canvas shows, from ShaderLabWeb's RGBA8 Model pass target: its R2T
// copy and the output quad each blend the texture over black, multiplying rgb
// by the alpha they sample. With alpha = 1 both are the identity.
Rgba8Image shown_image(const Rgba8Image& model_pass);

// The same from float colours (one fragment layer over the black clear): clamp
// and quantise as the RGBA8 target stores them (NaN becomes 0), then the passes.
Rgba8Image shown_image(const FloatImage& fragments);

}  // namespace glint
