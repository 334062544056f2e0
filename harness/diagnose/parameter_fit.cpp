#include "diagnose/parameter_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "reference/rasteriser.hpp"
#include "reference/shading_samples.hpp"

namespace glint {
namespace {

constexpr size_t kMinPixels = 32;
constexpr size_t kSearchPixels = 2048;   // the exponent search runs on a subsample; the final fit on all
constexpr double kRatioTolerance = 0.05; // a parameter within 5 % of the case's is the case's
constexpr double kExplainFailing = 0.01;
constexpr double kExplainRatio = 0.5;    // the fit must halve the closest accepted formulation's RMSE
constexpr double kAmbientAdded = 0.02;   // Lambert: an ambient coefficient above ~5 LSB is one the shader adds
constexpr double kSwapContrast = 0.1;    // kd and ks must differ by a tenth for a swap to show
constexpr double kSwapTolerance = 0.05;  // each fitted within 5 % of the other's case value (kRatioTolerance)

struct FitPixel {
    size_t candidate;
    glm::dvec3 shown;    // 0..1
    double diffuse;      // clamped <n,l>, interpolated like the model
};

using Vec = std::array<double, 3>;
using Mat = std::array<Vec, 3>;

// Solves (A + ridge*I) x = b for a symmetric 3x3 (or its leading n x n block).
Vec solve(Mat a, Vec b, int n) {
    for (int i = 0; i < n; ++i) a[i][i] += 1e-9 * (1.0 + a[i][i]);
    for (int col = 0; col < n; ++col) {
        int pivot = col;
        for (int r = col + 1; r < n; ++r)
            if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        std::swap(a[col], a[pivot]);
        std::swap(b[col], b[pivot]);
        for (int r = 0; r < n; ++r) {
            if (r == col || a[col][col] == 0.0) continue;
            const double f = a[r][col] / a[col][col];
            for (int c = col; c < n; ++c) a[r][c] -= f * a[col][c];
            b[r] -= f * b[col];
        }
    }
    Vec x{0, 0, 0};
    for (int i = 0; i < n; ++i) x[i] = a[i][i] != 0.0 ? b[i] / a[i][i] : 0.0;
    return x;
}

// How much of basis j is left once the others are projected out, as an RMS
// over the pixels: near zero, the images cannot tell term j from the others
// (a plane under a directional light has a constant <n,l>, just like ambient).
double independent_rms(const Mat& ata, int j, int n, size_t count) {
    if (n == 1) return std::sqrt(ata[0][0] / double(count));
    std::array<int, 2> o{};
    int k = 0;
    for (int i = 0; i < n; ++i)
        if (i != j) o[size_t(k++)] = i;
    double schur = ata[j][j];
    if (n == 2) {
        if (ata[o[0]][o[0]] > 0) schur -= ata[j][o[0]] * ata[j][o[0]] / ata[o[0]][o[0]];
    } else {
        const double a = ata[o[0]][o[0]], b = ata[o[0]][o[1]], d = ata[o[1]][o[1]];
        const double det = a * d - b * b;
        if (det > 0) {
            const double u = ata[j][o[0]], v = ata[j][o[1]];
            schur -= (d * u * u - 2 * b * u * v + a * v * v) / det;
        }
    }
    return std::sqrt(std::max(0.0, schur) / double(count));
}

struct ChannelFit {
    std::array<Vec, 3> coefficients{};  // per channel: ambient, diffuse, specular
    double sse = 0.0;
    Mat ata{};                          // of the last channel with the most pixels, for identifiability
    size_t count = 0;
};

class Fitter {
public:
    Fitter(const ShadingSamples<double>& samples, std::vector<FitPixel> pixels, bool specular)
        : samples_(samples), pixels_(std::move(pixels)), terms_(specular ? 3 : 2) {}

    double specular_at(const FitPixel& p, double exponent) const {
        return samples_.interpolated(p.candidate, [&](const TermSample<double>& s) {
            const double base = std::clamp(s.specular_dot, 0.0, 1.0);
            return base > 0.0 ? std::pow(base, exponent) : 0.0;
        });
    }

    // Least squares per channel, over every `stride`-th pixel, at one exponent.
    ChannelFit fit(double exponent, size_t stride) const {
        ChannelFit out;
        std::array<Mat, 3> ata{};
        std::array<Vec, 3> aty{};
        std::array<double, 3> yy{};
        std::array<size_t, 3> n{};
        for (size_t i = 0; i < pixels_.size(); i += stride) {
            const FitPixel& p = pixels_[i];
            const Vec basis{1.0, p.diffuse, terms_ == 3 ? specular_at(p, exponent) : 0.0};
            for (int c = 0; c < 3; ++c) {
                const double y = p.shown[c];
                if (y <= 0.0 || y >= 1.0) continue;  // clamped on screen: the model is not linear there
                ++n[size_t(c)];
                yy[size_t(c)] += y * y;
                for (int r = 0; r < terms_; ++r) {
                    aty[size_t(c)][size_t(r)] += basis[size_t(r)] * y;
                    for (int k = 0; k < terms_; ++k) ata[size_t(c)][size_t(r)][size_t(k)] += basis[size_t(r)] * basis[size_t(k)];
                }
            }
        }
        for (int c = 0; c < 3; ++c) {
            if (n[size_t(c)] < kMinPixels / 2) continue;
            const Vec x = solve(ata[size_t(c)], aty[size_t(c)], terms_);
            out.coefficients[size_t(c)] = x;
            // sse = y'y - 2 x'A'y + x'A'Ax
            double sse = yy[size_t(c)];
            for (int r = 0; r < terms_; ++r) {
                sse -= 2 * x[size_t(r)] * aty[size_t(c)][size_t(r)];
                for (int k = 0; k < terms_; ++k) sse += x[size_t(r)] * ata[size_t(c)][size_t(r)][size_t(k)] * x[size_t(k)];
            }
            out.sse += std::max(0.0, sse);
            if (n[size_t(c)] >= out.count) {
                out.count = n[size_t(c)];
                out.ata = ata[size_t(c)];
            }
        }
        return out;
    }

    int terms() const { return terms_; }
    const std::vector<FitPixel>& pixels() const { return pixels_; }

private:
    const ShadingSamples<double>& samples_;
    std::vector<FitPixel> pixels_;
    int terms_;
};

// The exponent that fits best: a grid over log2(s'/s) in [-4, 4], then a
// golden-section refinement around the best grid point.
double best_exponent(const Fitter& fitter, double shininess, size_t stride) {
    const auto cost = [&](double log_ratio) { return fitter.fit(shininess * std::exp2(log_ratio), stride).sse; };
    double best = 0.0, best_cost = cost(0.0);
    for (double r = -4.0; r <= 4.0001; r += 0.25) {
        const double c = cost(r);
        if (c < best_cost) best_cost = c, best = r;
    }
    // Best at the grid's edge: the exponent lies further out (a number written in
    // the shader, 16 where the case says 1000). Walk on while it keeps improving.
    if (std::abs(best) >= 4.0) {
        const double step = best > 0 ? 0.25 : -0.25;
        for (double r = best + step; std::abs(r) <= 16.0001; r += step) {
            const double c = cost(r);
            if (!(c < 0.99 * best_cost)) break;  // a flat cost (a term missing altogether) is no direction
            best_cost = c, best = r;
        }
    }
    double lo = best - 0.25, hi = best + 0.25;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double c1 = cost(x1), c2 = cost(x2);
    for (int i = 0; i < 14; ++i) {
        if (c1 < c2) {
            hi = x2, x2 = x1, c2 = c1;
            x1 = hi - g * (hi - lo), c1 = cost(x1);
        } else {
            lo = x1, x1 = x2, c1 = c2;
            x2 = lo + g * (hi - lo), c2 = cost(x2);
        }
    }
    const double refined = c1 < c2 ? x1 : x2;
    return shininess * std::exp2(std::min(c1, c2) < best_cost ? refined : best);
}

// The scalar that best maps direction e (per channel) onto the fitted
// coefficients x, and how far x is from being parallel to e (1 - cosine).
std::pair<double, double> project(const glm::dvec3& x, const glm::dvec3& e) {
    const double ee = glm::dot(e, e), xx = glm::dot(x, x);
    if (ee <= 0.0) return {0.0, 0.0};
    const double scale = glm::dot(x, e) / ee;
    const double cosine = xx > 0.0 ? glm::dot(x, e) / std::sqrt(xx * ee) : 1.0;
    return {scale, 1.0 - cosine};
}

}  // namespace

const FittedParameter* ParameterFit::find(Parameter which) const {
    for (const auto& p : parameters)
        if (p.parameter == which) return &p;
    return nullptr;
}

namespace {

const char* term_word(Parameter p) {
    switch (p) {
        case Parameter::ka: return "ambient";
        case Parameter::kd: return "diffuse";
        case Parameter::ks:
        case Parameter::shininess: break;
    }
    return "specular";
}

}  // namespace

std::string ParameterFit::text() const {
    std::vector<std::string> parts;
    for (const auto& p : parameters) {
        if (!p.determined) continue;
        const bool off = std::find(deviations.begin(), deviations.end(), deviation_of(p.parameter, p.ratio())) != deviations.end();
        if (!off) continue;
        if (p.parameter == Parameter::shininess) {
            parts.push_back(fmt::format("shininess ≈ {:.3g}, case {:.3g} ({:.2f}x)", p.fitted, p.expected, p.ratio()));
            continue;
        }
        std::string what;
        if (p.ratio() < 0.1) what = fmt::format(": the {} term is missing", term_word(p.parameter));
        else what = fmt::format(" ({:.2f}x)", p.ratio());
        parts.push_back(fmt::format("{} fitted {:.3f}, case {:.3f}{}", parameter_name(p.parameter), p.fitted, p.expected, what));
    }
    const auto has = [&](Deviation d) { return std::find(deviations.begin(), deviations.end(), d) != deviations.end(); };
    if (has(Deviation::ambient_added))
        if (const FittedParameter* ka = find(Parameter::ka))
            parts.push_back(fmt::format("an ambient term of {:.3f} times the object colour is added", ka->fitted));
    if (has(Deviation::kd_ks_swapped)) parts.push_back("kd and ks are swapped");
    if (std::find(deviations.begin(), deviations.end(), Deviation::specular_tinted) != deviations.end())
        parts.push_back(fmt::format("the specular colour is tinted (it departs from the light colour by {:.1f}°)",
                                    std::acos(std::clamp(1.0 - specular_tint, -1.0, 1.0)) * 180.0 / M_PI));
    std::string out;
    for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
    return out;
}

std::optional<ParameterFit> fit_parameters(const Scene& scene, const ReferenceImage& reference, const Rgba8Image& shown,
                                           const Tolerance& tolerance, double closest_accepted_rmse) {
    const RasterResult& raster = *reference.raster;
    const ShadingSamples<double> samples(scene, raster, Formulation{});
    const ModelInputs<double>& in = samples.inputs();
    const bool specular = has_specular(scene.task) && in.ks > 0.0;

    std::vector<FitPixel> pixels;
    for_each_full_pixel(raster, [&](int x, int y, size_t, uint32_t c) {
        if (reference.candidate_undefined[c]) return;
        const Rgba8& s = shown.at(x, y);
        const double d = samples.interpolated(c, [](const TermSample<double>& t) { return std::clamp(t.n_dot_l, 0.0, 1.0); });
        pixels.push_back({c, glm::dvec3(s.r, s.g, s.b) / 255.0, d});
    });
    if (pixels.size() < kMinPixels) return std::nullopt;
    const Fitter fitter(samples, std::move(pixels), specular);
    const size_t stride = std::max<size_t>(1, fitter.pixels().size() / kSearchPixels);
    const double exponent = specular ? best_exponent(fitter, in.shininess, stride) : in.shininess;
    const ChannelFit best = fitter.fit(exponent, 1);

    // Per-channel coefficients back to the handout's scalars: project on the colours the case multiplies them by.
    glm::dvec3 a, d, s;
    for (int c = 0; c < 3; ++c) {
        a[c] = best.coefficients[size_t(c)][0];
        d[c] = best.coefficients[size_t(c)][1];
        s[c] = best.coefficients[size_t(c)][2];
    }
    const glm::dvec3 surface = in.object_color * in.light_color;
    ParameterFit fit;
    fit.pixels = fitter.pixels().size();
    const size_t n = std::max<size_t>(1, best.count);
    const double lsb_per_unit = 255.0;
    const auto determined = [&](int j) { return independent_rms(best.ata, j, fitter.terms(), n) * lsb_per_unit > 2.0; };
    if (scene.task == Task::lambert) {
        fit.parameters.push_back({Parameter::kd, project(d, in.object_color).first, 1.0, determined(1)});
        // Lambert has no ambient term (expected 0): a shader that adds one shows it here.
        fit.parameters.push_back({Parameter::ka, project(a, in.object_color).first, 0.0, determined(0)});
    } else {
        fit.parameters.push_back({Parameter::ka, project(a, surface).first, in.ka, determined(0)});
        fit.parameters.push_back({Parameter::kd, project(d, surface).first, in.kd, determined(1)});
        if (specular) {
            // I_s times lightColor, or (an accepted variant) times objectColor * lightColor: whichever fits.
            const auto by_light = project(s, in.light_color), by_surface = project(s, surface);
            const auto& chosen = by_surface.second < by_light.second ? by_surface : by_light;
            fit.parameters.push_back({Parameter::ks, chosen.first, in.ks, determined(2)});
            fit.specular_tint = chosen.second;
            fit.parameters.push_back({Parameter::shininess, exponent, in.shininess, determined(2) && chosen.first > 0.05 * in.ks});
        }
    }

    // The residual at full resolution, in LSB of the shown image.
    double sum_sq = 0.0;
    size_t failing = 0, channels = 0;
    for (const FitPixel& p : fitter.pixels()) {
        const double spec = specular ? fitter.specular_at(p, exponent) : 0.0;
        bool fails = false;
        for (int c = 0; c < 3; ++c) {
            const double model = a[c] + d[c] * p.diffuse + s[c] * spec;
            const double e = 255.0 * (std::clamp(model, 0.0, 1.0) - p.shown[c]);
            sum_sq += e * e;
            ++channels;
            fails = fails || std::abs(e) > tolerance.lsb;
        }
        failing += fails;
    }
    fit.rmse = std::sqrt(sum_sq / double(std::max<size_t>(1, channels)));
    fit.failing_fraction = double(failing) / double(fit.pixels);
    // It explains the image only where it had something to fit: a black image
    // (alpha 0, or nothing lit) leaves no channel off the clamp, every
    // coefficient undetermined and a residual of 0, which says nothing.
    const bool fitted_something = best.count >= kMinPixels &&
                                  std::any_of(fit.parameters.begin(), fit.parameters.end(),
                                              [](const FittedParameter& p) { return p.determined; });
    // Within tolerance means at 99 % of the fitted pixels (a few stray ones may
    // lift the RMSE past it: ParameterFitTest pins that they do not count).
    fit.explains = fitted_something && fit.failing_fraction <= kExplainFailing &&
                   fit.rmse <= kExplainRatio * closest_accepted_rmse;

    for (const auto& p : fit.parameters) {
        if (!p.determined || p.expected == 0.0) continue;
        const double r = p.ratio();
        bool accepted = std::abs(r - 1.0) <= kRatioTolerance;
        if (p.parameter == Parameter::shininess && uses_half_vector(scene.task)) accepted = accepted || std::abs(r / 4.0 - 1.0) <= kRatioTolerance;
        if (!accepted) fit.deviations.push_back(deviation_of(p.parameter, r));
    }
    // Lambert with an ambient term: a constant of more than a few LSB everywhere on the object.
    if (const FittedParameter* ka = fit.find(Parameter::ka); scene.task == Task::lambert && ka && ka->determined &&
                                                             ka->fitted > kAmbientAdded)
        fit.deviations.push_back(Deviation::ambient_added);
    // A tint of a few degrees is a different colour; noise on a faint highlight is not.
    const FittedParameter* ks = fit.find(Parameter::ks);
    if (ks && ks->determined && ks->fitted > 0.05 && fit.specular_tint > 0.002) {
        // A tinted highlight has no one scale: its projection on the light colour is part of the tint.
        std::erase(fit.deviations, Deviation::specular_scaled);
        fit.deviations.push_back(Deviation::specular_tinted);
    }
    // kd and ks swapped: the diffuse term fitted at the case's ks and the
    // specular at its kd. Only where the case's two differ enough to tell.
    const FittedParameter* kd = fit.find(Parameter::kd);
    if (kd && ks && kd->determined && ks->determined && in.kd > 0.0 && in.ks > 0.0 &&
        std::abs(in.kd - in.ks) > kSwapContrast * std::max(in.kd, in.ks) &&
        std::abs(kd->fitted - in.ks) <= kSwapTolerance * in.ks && std::abs(ks->fitted - in.kd) <= kSwapTolerance * in.kd) {
        std::erase_if(fit.deviations, [](Deviation d) {
            return d == Deviation::diffuse_scaled || d == Deviation::diffuse_missing || d == Deviation::specular_scaled ||
                   d == Deviation::specular_missing;
        });
        fit.deviations.push_back(Deviation::kd_ks_swapped);
    }
    return fit;
}

}  // namespace glint
