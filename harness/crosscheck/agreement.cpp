#include "crosscheck/agreement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

namespace glint {

namespace {

int max_channel_difference(const Rgba8& a, const Rgba8& b) {
    return std::max({std::abs(int(a.r) - int(b.r)), std::abs(int(a.g) - int(b.g)), std::abs(int(a.b) - int(b.b))});
}

void require_same_size(const Rgba8Image& a, const Rgba8Image& b, const Image<Coverage>& coverage) {
    if (a.width != b.width || a.height != b.height || a.width != coverage.width || a.height != coverage.height)
        throw std::runtime_error(fmt::format("cross-check: image sizes differ ({}x{}, {}x{}, coverage {}x{})", a.width,
                                             a.height, b.width, b.height, coverage.width, coverage.height));
}

}  // namespace

BrowserAgreement measure_agreement(const Rgba8Image& llvmpipe, const Rgba8Image& browser,
                                   const Image<Coverage>& coverage, double threshold_lsb) {
    require_same_size(llvmpipe, browser, coverage);
    BrowserAgreement a;
    a.threshold_lsb = threshold_lsb;
    for (size_t i = 0; i < llvmpipe.size(); ++i) {
        const int d = max_channel_difference(llvmpipe.pixels[i], browser.pixels[i]);
        const bool beyond = d > threshold_lsb;
        switch (coverage.pixels[i]) {
            case Coverage::full:
                ++a.full;
                a.max_full_lsb = std::max(a.max_full_lsb, d);
                a.full_differ += beyond;
                break;
            case Coverage::partial:
                ++a.edge;
                a.max_edge_lsb = std::max(a.max_edge_lsb, d);
                a.edge_differ += beyond;
                break;
            case Coverage::none:
                ++a.background;
                a.background_differ += beyond;
                break;
        }
    }
    return a;
}

Rgba8Image agreement_map(const Rgba8Image& llvmpipe, const Rgba8Image& browser, const Image<Coverage>& coverage,
                         double threshold_lsb) {
    require_same_size(llvmpipe, browser, coverage);
    Rgba8Image out(llvmpipe.width, llvmpipe.height);
    for (size_t i = 0; i < llvmpipe.size(); ++i) {
        const Rgba8& s = llvmpipe.pixels[i];
        const int d = max_channel_difference(s, browser.pixels[i]);
        Rgba8& o = out.pixels[i];
        if (d > threshold_lsb) {
            const double t = std::clamp(std::log2(d / std::max(threshold_lsb, 1.0)) / 5.0, 0.0, 1.0);
            o = {255, uint8_t(std::lround(255 * t)), 0, 255};
        } else {
            const auto grey = uint8_t((int(s.r) + int(s.g) + int(s.b)) / 12);
            const bool edge = coverage.pixels[i] == Coverage::partial;
            o = {grey, grey, uint8_t(edge ? std::min(255, grey + 60) : grey), 255};
        }
    }
    return out;
}

std::string agreement_warning(const BrowserAgreement& a) {
    return fmt::format("implementation-dependent: Chromium's WebGL 2 ({}) and llvmpipe differ by more than {:g} LSB "
                       "at {} px away from edges ({} fully covered, {} background; up to {} LSB); the verdict is "
                       "llvmpipe's, but the student's browser may show something else",
                       a.browser.empty() ? "SwiftShader" : a.browser, a.threshold_lsb, a.off_edge_differ(),
                       a.full_differ, a.background_differ, a.max_full_lsb);
}

}  // namespace glint
