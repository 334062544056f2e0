#pragma once
// A colour channel as an RGBA8 target stores it and as the canvas shows it.
// Both the reference (its exact image) and the comparison read a channel this
// way, so it lives below both.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glint {

// UNORM conversion: clamped to [0, 1], rounded to nearest, a NaN as 0.
inline uint8_t to_unorm8(double v) {
    if (std::isnan(v)) return 0;
    return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

// A reference channel as the canvas shows it, 0..255 before rounding: clamped,
// and a NaN as 0 (what UNORM conversion gives). Inline: the comparison calls
// it three times per candidate.
inline double on_screen(double v) { return std::isnan(v) ? 0.0 : 255.0 * std::clamp(v, 0.0, 1.0); }

}  // namespace glint
