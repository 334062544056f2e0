#include "compare/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {
namespace {

// A reference channel as the canvas would show it, 0..255 unquantised; a NaN
// (a mistaken formulation's pow of a negative base) shows as 0, as UNORM conversion gives.
double on_screen(double v) { return std::isnan(v) ? 0.0 : 255.0 * std::clamp(v, 0.0, 1.0); }

glm::dvec3 to255(const glm::dvec4& v) { return {on_screen(v.r), on_screen(v.g), on_screen(v.b)}; }

// Largest per-channel distance, in LSB, between a shown RGBA8 pixel and a reference colour.
double channel_error(const Rgba8& shown, const glm::dvec4& ref) {
    const glm::dvec3 expected = to255(ref);
    double e = 0.0;
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(double(shown[c]) - expected[c]));
    return e;
}

bool defined(const glm::dvec4& v) { return std::isfinite(v.r) && std::isfinite(v.g) && std::isfinite(v.b); }

const char* coverage_name(Coverage c) {
    switch (c) {
        case Coverage::full: return "full";
        case Coverage::partial: return "partial";
        case Coverage::none: return "none";
    }
    return "?";
}

}  // namespace

CompareResult compare_images(const FloatImage& raw, const Rgba8Image& shown, const ReferenceImage& reference,
                             const Tolerance& tolerance) {
    const RasterResult& r = *reference.raster;
    const int W = reference.width(), H = reference.height();
    CompareResult out;
    out.error_map = Image<double>(W, H, 0.0);
    CompareMetrics& m = out.metrics;
    m.pixels = size_t(W) * size_t(H);
    std::vector<double> errors;
    errors.reserve(m.pixels);
    double sum_sq = 0.0;

    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const size_t p = r.pixel(x, y);
            const Rgba8& s = shown.at(x, y);
            const glm::vec4& raw_px = raw.at(x, y);
            const Coverage cov = r.coverage.at(x, y);
            m.full += cov == Coverage::full;
            m.partial += cov == Coverage::partial;
            m.none += cov == Coverage::none;

            const double exact_error = channel_error(s, reference.exact.at(x, y));
            double best = exact_error;
            glm::dvec4 best_ref = reference.exact.at(x, y);
            if (cov == Coverage::partial) {
                for (uint32_t c = r.first[p]; c < r.first[p + 1]; ++c) {
                    const double e = channel_error(s, reference.candidate_colour[c]);
                    if (e < best) { best = e; best_ref = reference.candidate_colour[c]; }
                }
                if (r.background_possible[p]) {
                    const double e = channel_error(s, kBackground);
                    if (e < best) { best = e; best_ref = kBackground; }
                }
                if (best <= tolerance.lsb && exact_error > tolerance.lsb) ++m.partial_exact_differs;
            }
            // A NaN or Inf in the output fails only where the reference itself is defined.
            const bool non_finite = (!std::isfinite(raw_px.r) || !std::isfinite(raw_px.g) || !std::isfinite(raw_px.b)) &&
                                    defined(best_ref);
            const bool fails = best > tolerance.lsb || non_finite;
            if (non_finite) ++m.nan_inf;
            out.error_map.at(x, y) = non_finite ? std::numeric_limits<double>::quiet_NaN() : best;
            errors.push_back(best);
            m.max_error = std::max(m.max_error, best);
            for (int c = 0; c < 3; ++c) {
                const double d = double(s[c]) - to255(best_ref)[c];
                sum_sq += d * d;
            }
            if (fails) {
                ++m.failing;
                if (cov == Coverage::full) ++m.full_failing;
                if (m.first_failures.size() < 8)
                    m.first_failures.push_back({x, H - 1 - y, to255(best_ref), {double(s.r), double(s.g), double(s.b)},
                                                best, coverage_name(cov)});
            }
        }
    }
    m.rmse = m.pixels ? std::sqrt(sum_sq / double(3 * m.pixels)) : 0.0;
    if (!errors.empty()) {
        const size_t k = std::min(errors.size() - 1, size_t(std::ceil(0.99 * double(errors.size()))) - 1);
        std::nth_element(errors.begin(), errors.begin() + long(k), errors.end());
        m.p99_error = errors[k];
    }
    m.failing_fraction = m.pixels ? double(m.failing) / double(m.pixels) : 0.0;
    m.passed = long(m.failing) <= tolerance.max_failing_pixels && m.nan_inf == 0;
    return out;
}

}  // namespace glint
