#include "compare/shown_image.hpp"

#include <algorithm>
#include <cmath>

namespace glint {

RawAnomalies scan_raw(const FloatImage& raw) {
    RawAnomalies a;
    for (const auto& p : raw.pixels) {
        bool neg = false, big = false, nan = false, inf = false;
        for (int c = 0; c < 3; ++c) {
            nan |= std::isnan(p[c]);
            inf |= std::isinf(p[c]);
            neg |= p[c] < 0.0f;
            big |= p[c] > 1.0f && !std::isinf(p[c]);
        }
        a.negative += neg;
        a.above_one += big;
        a.nan += nan;
        a.inf += inf;
        a.alpha_not_one += p.a != 1.0f;
    }
    return a;
}

uint8_t to_unorm8(double v) {
    if (std::isnan(v)) return 0;
    return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

Rgba8Image shown_image(const FloatImage& raw) {
    Rgba8Image out(raw.width, raw.height);
    const auto q = [](double v) { return double(to_unorm8(v)) / 255.0; };
    for (size_t i = 0; i < raw.size(); ++i) {
        const glm::vec4& p = raw.pixels[i];
        // The raw target already holds the Model pass blended over (0,0,0,1):
        // rgb * a with alpha a^2 + 1 - a. ShaderLabWeb's RGBA8 target stores that
        // quantised; the R2T copy and the output quad each blend it over black
        // again, multiplying by the alpha they sample. With alpha = 1 all of this
        // is the identity and the result is exact.
        double rgb[3] = {q(p.r), q(p.g), q(p.b)};
        double alpha = q(p.a);
        for (int pass = 0; pass < 2; ++pass) {
            for (double& c : rgb) c = q(c * alpha);
            alpha = q(alpha * alpha + (1.0 - alpha));
        }
        out.pixels[i] = {to_unorm8(rgb[0]), to_unorm8(rgb[1]), to_unorm8(rgb[2]), 255};
    }
    return out;
}

}  // namespace glint
