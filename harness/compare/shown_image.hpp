#pragma once
// From the raw RGBA32F render to what a student sees in ShaderLabWeb: its
// RGBA8 canvas after the Model pass, the R2T copy and the output quad.
#include <cstddef>

#include "util/image.hpp"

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

// Clamp, apply the two further alpha multiplications of ShaderLabWeb's pass
// chain (exact for alpha = 1, and for a single fragment layer otherwise),
// quantise with round-to-nearest. NaN becomes 0, as UNORM conversion does.
Rgba8Image shown_image(const FloatImage& raw);

uint8_t to_unorm8(double v);

}  // namespace glint
