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

Rgba8Image shown_image(const Rgba8Image& model_pass) {
    Rgba8Image out(model_pass.width, model_pass.height);
    const auto q = [](double v) { return double(to_unorm8(v)) / 255.0; };
    for (size_t i = 0; i < model_pass.size(); ++i) {
        const Rgba8& p = model_pass.pixels[i];
        double rgb[3] = {p.r / 255.0, p.g / 255.0, p.b / 255.0};
        double alpha = p.a / 255.0;
        for (int pass = 0; pass < 2; ++pass) {
            for (double& c : rgb) c = q(c * alpha);
            alpha = q(alpha * alpha + (1.0 - alpha));
        }
        out.pixels[i] = {to_unorm8(rgb[0]), to_unorm8(rgb[1]), to_unorm8(rgb[2]), 255};
    }
    return out;
}

Rgba8Image shown_image(const FloatImage& fragments) {
    Rgba8Image model_pass(fragments.width, fragments.height);
    for (size_t i = 0; i < fragments.size(); ++i) {
        const glm::vec4& f = fragments.pixels[i];
        const double a = std::isnan(f.a) ? 0.0 : std::clamp(double(f.a), 0.0, 1.0);
        // SRC_ALPHA / ONE_MINUS_SRC_ALPHA over the (0,0,0,1) clear.
        const auto c = [&](float v) { return to_unorm8((std::isnan(v) ? 0.0 : std::clamp(double(v), 0.0, 1.0)) * a); };
        model_pass.pixels[i] = {c(f.r), c(f.g), c(f.b), to_unorm8(a * a + (1.0 - a))};
    }
    return shown_image(model_pass);
}

}  // namespace glint
