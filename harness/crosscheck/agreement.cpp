#include "crosscheck/agreement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

namespace glint {

namespace {

int max_channel_difference(const Rgba8& a, const Rgba8& b) {
    return std::max({std::abs(int(a.r) - int(b.r)), std::abs(int(a.g) - int(b.g)), std::abs(int(a.b) - int(b.b))});
}

bool other_size(const Image<uint8_t>* mask, const Rgba8Image& a) {
    return mask && (mask->width != a.width || mask->height != a.height);
}

void require_same_size(const Rgba8Image& a, const Rgba8Image& b, const Image<Coverage>& coverage,
                       AgreementMasks masks) {
    if (a.width != b.width || a.height != b.height || a.width != coverage.width || a.height != coverage.height ||
        other_size(masks.silhouette, a) || other_size(masks.undefined, a))
        throw std::runtime_error(fmt::format("cross-check: image sizes differ ({}x{}, {}x{}, coverage {}x{})", a.width,
                                             a.height, b.width, b.height, coverage.width, coverage.height));
}

struct At {
    int x = 0, y = 0;
};

// A difference two correct implementations may both make, in the map.
constexpr Rgba8 kToleratedColour{0, 200, 200, 255};

enum class PixelClass : uint8_t { within, edge, near_edge, shift, undefined, flagged };

bool next_to_edge(const Image<Coverage>& coverage, const Image<uint8_t>* silhouette, At at) {
    const auto [x, y] = at;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= coverage.width || ny >= coverage.height) continue;
            if (coverage.at(nx, ny) == Coverage::partial && (!silhouette || silhouette->at(nx, ny))) return true;
        }
    return false;
}

// `value` within `threshold` of the per-channel range of `image`'s 3x3
// neighbourhood of (x, y): what `image` would show sampled up to a pixel away.
bool within_neighbourhood(const Rgba8Image& image, At at, const Rgba8& value, double threshold) {
    const auto [x, y] = at;
    std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
            const Rgba8& p = image.at(nx, ny);
            const std::array<int, 3> c{p.r, p.g, p.b};
            for (size_t k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], c[k]);
                hi[k] = std::max(hi[k], c[k]);
            }
        }
    const std::array<int, 3> v{value.r, value.g, value.b};
    for (size_t k = 0; k < 3; ++k)
        if (v[k] < lo[k] - threshold || v[k] > hi[k] + threshold) return false;
    return true;
}

// The first class that explains the pixel's difference `d`, in the header's order.
PixelClass classify(const Rgba8Image& llvmpipe, const Rgba8Image& browser, const Image<Coverage>& coverage,
                    double threshold, AgreementMasks masks, At at, int d) {
    if (d <= threshold) return PixelClass::within;
    if (coverage.at(at.x, at.y) == Coverage::partial) return PixelClass::edge;
    if (next_to_edge(coverage, masks.silhouette, at)) return PixelClass::near_edge;
    if (within_neighbourhood(llvmpipe, at, browser.at(at.x, at.y), threshold) &&
        within_neighbourhood(browser, at, llvmpipe.at(at.x, at.y), threshold))
        return PixelClass::shift;
    if (masks.undefined && masks.undefined->at(at.x, at.y)) return PixelClass::undefined;
    return PixelClass::flagged;
}

}  // namespace

BrowserAgreement measure_agreement(const Rgba8Image& llvmpipe, const Rgba8Image& browser,
                                   const Image<Coverage>& coverage, double threshold_lsb, AgreementMasks masks) {
    require_same_size(llvmpipe, browser, coverage, masks);
    BrowserAgreement a;
    a.threshold_lsb = threshold_lsb;
    for (int y = 0; y < llvmpipe.height; ++y)
        for (int x = 0; x < llvmpipe.width; ++x) {
            const int d = max_channel_difference(llvmpipe.at(x, y), browser.at(x, y));
            const Coverage cov = coverage.at(x, y);
            if (cov == Coverage::full) {
                ++a.full;
                a.max_full_lsb = std::max(a.max_full_lsb, d);
            } else if (cov == Coverage::partial) {
                ++a.edge;
                a.max_edge_lsb = std::max(a.max_edge_lsb, d);
            } else {
                ++a.background;
            }
            switch (classify(llvmpipe, browser, coverage, threshold_lsb, masks, {x, y}, d)) {
                case PixelClass::within: break;
                case PixelClass::edge: ++a.edge_differ; break;
                case PixelClass::near_edge: ++a.near_edge_differ; break;
                case PixelClass::shift: ++a.shift_differ; break;
                case PixelClass::undefined: ++a.undefined_differ; break;
                case PixelClass::flagged:
                    a.max_flagged_lsb = std::max(a.max_flagged_lsb, d);
                    (cov == Coverage::full ? a.full_differ : a.background_differ) += 1;
                    break;
            }
        }
    return a;
}

Rgba8Image agreement_map(const Rgba8Image& llvmpipe, const Rgba8Image& browser, const Image<Coverage>& coverage,
                         double threshold_lsb, AgreementMasks masks) {
    require_same_size(llvmpipe, browser, coverage, masks);
    Rgba8Image out(llvmpipe.width, llvmpipe.height);
    for (int y = 0; y < llvmpipe.height; ++y)
        for (int x = 0; x < llvmpipe.width; ++x) {
            const Rgba8& s = llvmpipe.at(x, y);
            const int d = max_channel_difference(s, browser.at(x, y));
            Rgba8& o = out.at(x, y);
            const auto grey = uint8_t((int(s.r) + int(s.g) + int(s.b)) / 12);
            switch (classify(llvmpipe, browser, coverage, threshold_lsb, masks, {x, y}, d)) {
                case PixelClass::flagged: {
                    // 2^5 = 32 times the threshold and more is full yellow.
                    const double t = std::clamp(std::log2(d / std::max(threshold_lsb, 1.0)) / 5.0, 0.0, 1.0);
                    o = {255, uint8_t(std::lround(255 * t)), 0, 255};
                    break;
                }
                case PixelClass::near_edge:
                case PixelClass::shift:
                case PixelClass::undefined: o = kToleratedColour; break;
                case PixelClass::within:
                case PixelClass::edge: {
                    const bool edge = coverage.at(x, y) == Coverage::partial;
                    o = {grey, grey, uint8_t(edge ? std::min(255, grey + 60) : grey), 255};
                    break;
                }
            }
        }
    return out;
}

std::string agreement_warning(const BrowserAgreement& a) {
    return fmt::format("implementation-dependent: Chromium's WebGL 2 ({}) and llvmpipe differ by more than {:g} LSB "
                       "at {} px away from edges ({} fully covered, {} background; up to {} LSB), where no "
                       "rasterisation or interpolation difference of two correct implementations explains it; the "
                       "verdict is llvmpipe's, but the student's browser may show something else",
                       a.browser.empty() ? "SwiftShader" : a.browser, a.threshold_lsb, a.off_edge_differ(),
                       a.full_differ, a.background_differ, a.max_flagged_lsb);
}

}  // namespace glint
