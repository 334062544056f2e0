#include "compare/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "reference/undefined_ops.hpp"

namespace glint {
namespace {

glm::dvec3 to255(const glm::dvec3& v) { return {on_screen(v.r), on_screen(v.g), on_screen(v.b)}; }

// Largest per-channel distance, in LSB, between a shown RGBA8 pixel and a reference colour.
double channel_error(const Rgba8& shown, const glm::dvec3& expected) {
    double e = 0.0;
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(double(shown[c]) - expected[c]));
    return e;
}

bool defined(const glm::dvec3& v) { return std::isfinite(v.r) && std::isfinite(v.g) && std::isfinite(v.b); }

const char* coverage_name(Coverage c) {
    switch (c) {
        case Coverage::full: return "full";
        case Coverage::partial: return "partial";
        case Coverage::none: return "none";
    }
    return "?";
}

}  // namespace

std::string undefined_ops_text(uint8_t ops) {
    std::string out;
    for (UndefinedOp op : {kNormalizeZero, kPowUndefined, kRoundingDecides})
        if (ops & op) out += (out.empty() ? "" : ", ") + undefined_op_name(op);
    return out;
}

std::string stability_text(const CompareMetrics& m) {
    // Past about an LSB of spread a correct fp32 shader's image visibly depends on its evaluation order.
    std::string out = !m.spread_estimated ? std::string("within the plain tolerance")
                                          : fmt::format("{} (fp32 spread up to {:.3g} LSB)",
                                                        m.max_spread > kStiffSpreadLsb ? "stiff" : "stable", m.max_spread);
    if (!m.undefined && !m.ill_conditioned) return out;
    out += "; ";
    if (m.ill_conditioned) out += std::to_string(m.ill_conditioned) + " ill-conditioned";
    if (m.undefined) out += (m.ill_conditioned ? " and " : "") + std::to_string(m.undefined) + " undefined";
    return out + " pixels";
}

CompareResult compare_images(const StudentImage& student, const ReferenceImage& reference,
                             const Tolerance& tolerance, const Conditioning* conditioning, NanOutput nan_output,
                             const std::vector<uint32_t>* pixels) {
    const RasterResult& r = *reference.raster;
    const int W = reference.width(), H = reference.height();
    CompareResult out;
    // A sampled comparison (a diagnosis screening its formulations) needs only
    // the figures, and runs dozens of times per case: no per-pixel maps.
    const bool sampled = pixels != nullptr;
    if (!sampled) {
        out.error_map = Image<double>(W, H, 0.0);
        out.status = Image<PixelStatus>(W, H, PixelStatus::judged);
    }
    CompareMetrics& m = out.metrics;
    m.spread_estimated = conditioning != nullptr;
    m.pixels = sampled ? pixels->size() : size_t(W) * size_t(H);
    std::vector<double> errors;  // for the 99th percentile (not in a sampled comparison: screening needs none)
    if (!sampled) errors.reserve(m.pixels);
    double sum_sq = 0.0;

    // A value the pixel may take, with how far a correct fp32 evaluation may
    // land from it and whether the reference met an undefined operation there.
    struct Option {
        glm::dvec3 colour;
        double spread = 0.0;
        uint8_t undefined = 0;
    };
    const auto candidate = [&](uint32_t c) {
        return Option{reference.candidate_colour[c], conditioning ? double(conditioning->spread[c]) : 0.0,
                      c < reference.candidate_undefined.size() ? reference.candidate_undefined[c] : uint8_t(0)};
    };
    std::vector<Option> options;

    // A judged pixel's figures: the chosen option's error, beyond its own spread (excess) and as is.
    const auto record = [&](int x, int y, const Rgba8& s, const glm::vec4& raw_px, Coverage cov, double best_excess,
                            double best, double best_spread, const glm::dvec3& best_ref, bool best_defined) {
        m.max_spread = std::max(m.max_spread, best_spread);
        // A NaN or Inf in the output fails wherever the reference is defined (every
        // judged pixel), unless the formulation under test predicts it there.
        const bool non_finite = (!std::isfinite(raw_px.r) || !std::isfinite(raw_px.g) || !std::isfinite(raw_px.b)) &&
                                !(nan_output == NanOutput::matches_nan && !best_defined);
        const bool fails = best_excess > tolerance.lsb || non_finite;
        if (non_finite) ++m.nan_inf;
        if (!sampled) {
            out.error_map.at(x, y) = non_finite ? std::numeric_limits<double>::quiet_NaN() : best;
            errors.push_back(best);
        }
        ++m.judged;
        m.max_error = std::max(m.max_error, best);
        for (int c = 0; c < 3; ++c) {
            const double d = double(s[c]) - best_ref[c];
            sum_sq += d * d;
        }
        if (fails) {
            ++m.failing;
            if (cov == Coverage::full) ++m.full_failing;
            if (m.first_failures.size() < 8)
                m.first_failures.push_back({x, H - 1 - y, best_ref, {double(s.r), double(s.g), double(s.b)}, best,
                                            coverage_name(cov)});
        }
    };

    const auto visit = [&](int x, int y) {
        const size_t p = r.pixel(x, y);
        const Rgba8& s = student.shown.at(x, y);
        const glm::vec4& raw_px = student.raw.at(x, y);
        const Coverage cov = r.coverage.at(x, y);
        m.full += cov == Coverage::full;
        m.partial += cov == Coverage::partial;
        m.none += cov == Coverage::none;

        // The first option is GL's exact coverage: the winner, or the background.
        // A full pixel has that one only (most pixels: no list to build).
        options.clear();
        if (r.has_winner[p]) options.push_back(candidate(r.first[p]));
        else options.push_back({glm::dvec3(kBackground)});
        if (cov == Coverage::full) {
            const Option& o = options[0];
            if (!o.undefined && o.spread <= Conditioning::kIllConditioned) {
                const glm::dvec3 expected = to255(o.colour);
                const double e = channel_error(s, expected);
                record(x, y, s, raw_px, cov, e - o.spread, e, o.spread, expected, defined(o.colour));
                return;
            }
        }
        if (cov == Coverage::partial) {
            for (uint32_t c = r.first[p] + (r.has_winner[p] ? 1 : 0); c < r.first[p + 1]; ++c) options.push_back(candidate(c));
            if (r.background_possible[p] && r.has_winner[p]) options.push_back({glm::dvec3(kBackground)});
        }
        const auto judgeable = [](const Option& o) { return !o.undefined && o.spread <= Conditioning::kIllConditioned; };
        if (!std::all_of(options.begin(), options.end(), judgeable)) {
            // No verdict here: the pixel may take a value GLSL leaves undefined, or
            // one that a correct fp32 evaluation may put anywhere. At a partial pixel
            // one such candidate is enough, since the sample may belong to it.
            const bool undefined = std::any_of(options.begin(), options.end(), [](auto& o) { return o.undefined != 0; });
            if (!sampled) out.status.at(x, y) = undefined ? PixelStatus::undefined : PixelStatus::ill_conditioned;
            if (undefined) {
                ++m.undefined;
                for (const auto& o : options) m.undefined_ops |= o.undefined;
            } else {
                ++m.ill_conditioned;
            }
            return;
        }
        // The best option is the one the shown value exceeds by the least, beyond its own spread.
        double best_excess = std::numeric_limits<double>::infinity(), best = 0.0, best_spread = 0.0;
        glm::dvec3 best_ref = to255(glm::dvec3(kBackground));
        bool best_defined = true, exact_ok = false;
        for (size_t k = 0; k < options.size(); ++k) {
            const Option& o = options[k];
            if (!judgeable(o)) continue;
            const glm::dvec3 expected = to255(o.colour);
            const double e = channel_error(s, expected);
            if (k == 0) exact_ok = e - o.spread <= tolerance.lsb;
            if (e - o.spread < best_excess) {
                best_excess = e - o.spread;
                best = e;
                best_spread = o.spread;
                best_ref = expected;
                best_defined = defined(o.colour);
            }
        }
        if (cov == Coverage::partial && best_excess <= tolerance.lsb && !exact_ok) ++m.partial_exact_differs;
        record(x, y, s, raw_px, cov, best_excess, best, best_spread, best_ref, best_defined);
    };
    if (sampled) {
        for (uint32_t p : *pixels) visit(int(p % uint32_t(W)), int(p / uint32_t(W)));
    } else {
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) visit(x, y);
    }
    m.rmse = m.judged ? std::sqrt(sum_sq / double(3 * m.judged)) : 0.0;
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
