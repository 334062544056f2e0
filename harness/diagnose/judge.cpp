#include "diagnose/judge.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <span>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "diagnose/bounded_screen.hpp"
#include "diagnose/compact_sample.hpp"
#include "reference/undefined_ops.hpp"
#include "util/stopwatch.hpp"

namespace glint {

namespace {

// A wrong diagnosis is worse than none, so the bars are high. The mistake's
// image must be at least four times closer to the student's than the closest
// accepted variant, measured either way: by RMSE (when the mistake is also
// within a few LSB in absolute terms), or by the fraction of pixels beyond
// tolerance (when nearly all pixels match the mistake). The second form
// catches small errors whose RMSE drowns in the 0.29 LSB quantisation noise,
// but it must rest on more than a handful of pixels and still lower the RMSE
// measurably: a stiff case's one stray pixel explains nothing.
constexpr double kExplainRmseLsb = 3.0;
constexpr double kExplainFailingFraction = 0.02;
constexpr double kExplainRatio = 0.25;
constexpr double kMeasurablyCloser = 0.8;

// The fp32 spread rescues pixels where a stiff case's evaluation is fragile:
// a highlight, a grazing angle — a small part of the object. A formulation
// failing more than this fraction of its judged pixels at the plain tolerance
// is not one a spread could make pass, and its estimate is not worth its cost.
constexpr double kNearFailingFraction = 0.25;
constexpr size_t kMaxNear = 3;

// The candidates of every pixel a plain comparison failed: where the fp32
// spread could change the verdict, so the only place worth estimating it.
std::vector<uint8_t> failing_candidates(const CompareResult& cmp, const RasterResult& r, double lsb,
                                        std::vector<uint8_t> mask = {}) {
    mask.resize(r.candidates.size(), 0);
    for (size_t p = 0; p < cmp.error_map.size(); ++p) {
        const double e = cmp.error_map.pixels[p];
        if (cmp.status.pixels[p] != PixelStatus::judged || !(std::isnan(e) || e > lsb)) continue;
        std::fill(mask.begin() + r.first[p], mask.begin() + r.first[p + 1], uint8_t(1));
    }
    return mask;
}

// A mistake that predicts only part of the image explains nothing: what it
// leaves out could be anything. Past this fraction of the judged and
// the object's pixels, it is not held to the image at all.
constexpr double kMaxUnpredicted = 0.1;

size_t unpredicted(const CompareMetrics& m, size_t reference_undefined) {
    return m.undefined > reference_undefined ? m.undefined - reference_undefined : 0;
}

bool predicts_enough(const CompareMetrics& m, size_t reference_undefined) {
    const size_t left_out = unpredicted(m, reference_undefined);
    const size_t covered = m.full + m.partial;  // the background is no prediction of the object
    return left_out == 0 || double(left_out) <= kMaxUnpredicted * double(covered);
}

// The pixels a mistake leaves unpredicted are where its image is most
// fragile, which may be just where the student's differs (a highlight): they
// count as failing ones when the mistake is held to explains().
void count_unpredicted_as_failing(MistakeMatch& match, const CompareMetrics& m, size_t reference_undefined) {
    if (m.pixels == 0) return;
    match.failing_fraction += double(unpredicted(m, reference_undefined)) / double(m.pixels);
}

bool closer(const CompareMetrics& a, const CompareMetrics& b) {
    return a.failing < b.failing || (a.failing == b.failing && a.rmse < b.rmse);
}

}  // namespace

bool explains(const MistakeMatch& m, const CompareMetrics& closest) {
    const bool by_rmse = m.rmse <= kExplainRmseLsb && m.rmse <= kExplainRatio * closest.rmse;
    const bool by_pixels = m.failing_fraction <= kExplainFailingFraction &&
                           m.failing_fraction <= kExplainRatio * closest.failing_fraction &&
                           closest.failing >= kExplainMinFailingPixels && m.rmse <= kMeasurablyCloser * closest.rmse;
    return by_rmse || by_pixels;
}

namespace {

// Pixels worth screening a formulation on: every fourth pixel in each
// direction (the grid, an unbiased sample of the image), and the pixels
// `against` fails — all of them when they are few (a subtle difference shows
// only there), an even sample of about kScreenFailing when they are many.
// Indices y * width + x, for compare_images.
constexpr size_t kScreenFailing = 1024;

struct Sample {
    std::vector<uint32_t> grid;     // every fourth pixel each way
    std::vector<uint32_t> all;      // the grid and the failing pixels sampled
    std::vector<uint32_t> failing;  // the pixels of `all` that `against` fails
};

Sample screening_pixels(const CompareResult& against, double lsb) {
    const int W = against.error_map.width, H = against.error_map.height;
    const auto fails = [&](size_t p) {
        const double e = against.error_map.pixels[p];
        return std::isnan(e) || e > lsb;
    };
    size_t failing = 0;
    for (size_t p = 0; p < against.error_map.size(); ++p) failing += fails(p);
    const size_t stride = std::max<size_t>(1, failing / kScreenFailing);
    Sample sample;
    size_t seen = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t p = size_t(y) * size_t(W) + size_t(x);
            const bool failing_here = fails(p);
            const bool on_grid = x % 4 == 0 && y % 4 == 0;
            if (on_grid) sample.grid.push_back(uint32_t(p));
            if (on_grid || (failing_here && seen % stride == 0)) {
                sample.all.push_back(uint32_t(p));
                if (failing_here) sample.failing.push_back(uint32_t(p));
            }
            seen += failing_here;
        }
    return sample;
}

std::vector<uint8_t> candidates_of(const std::vector<uint32_t>& pixels, const RasterResult& r) {
    std::vector<uint8_t> mask(r.candidates.size(), 0);
    for (uint32_t p : pixels) std::fill(mask.begin() + r.first[p], mask.begin() + r.first[p + 1], uint8_t(1));
    return mask;
}

// Formulations `fs` compared with the image on the sample only, a first,
// cheap look that shades just the sample's candidates (on the sample as an
// image of its own: diagnose/compact_sample.hpp): each one's figures on the
// whole sample and (`on_grid`) on its grid.
struct Screened {
    CompareMetrics all, grid;
};

std::vector<Screened> screen(const Scene& scene, const RasterResult& raster, std::span<const Formulation> fs,
                             const Sample& sample, const StudentImage& student, const Tolerance& tolerance,
                             const Conditioning* spread, NanOutput nan_output, bool on_grid,
                             VertexCache<double>& cache, const std::vector<uint8_t>* undefined_from = nullptr) {
    const CompactSample compact = compact_sample(raster, student, sample.all);
    const std::vector<uint32_t> grid = on_grid ? compact_positions(sample.all, sample.grid) : std::vector<uint32_t>{};
    Conditioning compact_spread;
    if (spread) compact_spread.spread = compact.gather(spread->spread);
    const Conditioning* spread_here = spread ? &compact_spread : nullptr;
    const std::vector<uint8_t> undefined = undefined_from ? compact.gather(*undefined_from) : std::vector<uint8_t>{};
    std::vector<Screened> out(fs.size());
    for_each_shaded(scene, compact.raster, fs, nullptr, [&](size_t i, ReferenceImage&& shaded) {
        if (undefined_from) take_reference_undefined(shaded, undefined);
        out[i].all = compare_images(compact.student, shaded, tolerance, spread_here, nan_output, &compact.all).metrics;
        if (on_grid)
            out[i].grid = compare_images(compact.student, shaded, tolerance, spread_here, nan_output, &grid).metrics;
    }, &cache);
    return out;
}

// An accepted variant is shaded in full while the sample leaves it in the
// running: when it fails no more sample pixels than the case allows, or when
// the grid (an unbiased sample: each of its pixels stands for `scale`) puts
// its failing pixels well below the reference's. A student who wrote the
// variant matches it wherever it differs from the reference, so it fails at
// most a stiff case's highlight; a variant failing about as much as the
// reference is not what the student wrote. The margin covers the grid's
// sampling error.
bool still_running(const Screened& on_sample, const Tolerance& tolerance, size_t reference_failing, double scale) {
    return long(on_sample.all.failing) <= tolerance.max_failing_pixels ||
           scale * double(on_sample.grid.failing) <= 0.5 * double(reference_failing) + 64.0;
}

// Whether the case is stiff where the reference fails: at a tenth or more of
// the sampled failing pixels, the reference's own fp32 spread passes an LSB.
// There a correct variant may fail at the plain tolerance as much as a wrong
// one (a highlight over a whole plane at shininess 10^6), so the grid cannot
// tell them apart and every variant is judged in full, its spread included.
bool stiff_where_failing(const RasterResult& r, const Sample& sample,
                         const std::function<Conditioning(const std::vector<uint8_t>&)>& spread_at) {
    const std::vector<uint32_t>& failing = sample.failing;
    if (failing.empty()) return false;
    const std::vector<uint8_t> mask = candidates_of(failing, r);
    const Conditioning c = spread_at(mask);
    size_t stiff = 0;
    for (uint32_t p : failing)
        for (uint32_t k = r.first[p]; k < r.first[p + 1]; ++k)
            if (c.spread[k] > kStiffSpreadLsb) {
                ++stiff;
                break;
            }
    return 10 * stiff >= failing.size();
}


// The memo's full reference of each accepted formulation in `which` that it
// lacks, shaded together (formulations sharing a geometry share its evaluation).
void shade_missing(const Scene& scene, JudgeMemo& m, const std::vector<size_t>& which) {
    std::vector<Formulation> fs;
    std::vector<size_t> index;
    for (size_t i : which)
        if (!m.refs[i]) {
            fs.push_back(m.accepted[i]);
            index.push_back(i);
        }
    if (fs.empty()) return;
    std::vector<ReferenceImage> shaded = shade_references(scene, m.raster, fs, nullptr, m.vertices.get());
    for (size_t k = 0; k < index.size(); ++k) m.refs[index[k]] = std::move(shaded[k]);
}

// Formulation i's spread at the candidates `mask` marks (every one when null),
// zero elsewhere: what a fresh estimate at `mask` returns. Only candidates no
// earlier call estimated are estimated now.
Conditioning spread_at(const Scene& scene, JudgeMemo& m, size_t i, const std::vector<uint8_t>* mask) {
    const size_t n = m.raster->candidates.size();
    if (m.estimated[i].size() != n) {
        m.spreads[i].spread.assign(n, 0.0f);
        m.estimated[i].assign(n, 0);
    }
    const auto wanted = [&](size_t k) { return !mask || mask->empty() || (*mask)[k]; };
    std::vector<uint8_t> missing(n, 0);
    bool any = false;
    for (size_t k = 0; k < n; ++k)
        if (wanted(k) && !m.estimated[i][k]) missing[k] = 1, any = true;
    if (any) {
        const Conditioning c = std::move(
            estimate_conditioning(scene, std::span(&*m.refs[i], 1), std::span(&m.accepted[i], 1), &missing)[0]);
        for (size_t k = 0; k < n; ++k)
            if (missing[k]) {
                m.spreads[i].spread[k] = c.spread[k];
                m.estimated[i][k] = 1;
            }
    }
    Conditioning out;
    out.spread.assign(n, 0.0f);
    for (size_t k = 0; k < n; ++k)
        if (wanted(k)) out.spread[k] = m.spreads[i].spread[k];
    return out;
}

// A point light that a mistake moves inside the object's bounds (a headlight
// taken through V lands on the world origin) leaves the front unlit: an image
// of ambient only, which many mistakes draw. Naming that one would be a guess.
bool light_moved_inside_object(const Scene& scene, const Formulation& f) {
    if (!f.geometry.light_in_view_space || scene.light.type != LightType::point || !scene.mesh) return false;
    const glm::dvec3 moved(scene.view_matrix() * glm::dvec4(scene.light.position, 1.0));
    const glm::dmat4 model = scene.model_matrix();
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const auto& p : scene.mesh->positions) {
        const glm::dvec3 w(model * glm::dvec4(p, 1.0));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    return glm::all(glm::greaterThanEqual(moved, lo)) && glm::all(glm::lessThanEqual(moved, hi));
}

}  // namespace

Judgement judge(const Scene& scene, const StudentImage& student, const Tolerance& tolerance,
                const JudgeOptions& options, JudgeMemo* memo) {
    Judgement j;
    Stopwatch reference_time;
    JudgeMemo local;
    JudgeMemo& m = memo ? *memo : local;
    if (!m.raster) {
        m.raster = rasterise_scene(scene, tolerance.coverage_margin);
        m.accepted = accepted_formulations(scene.task);
        m.refs.assign(m.accepted.size(), std::nullopt);
        m.spreads.assign(m.accepted.size(), Conditioning{});
        m.estimated.assign(m.accepted.size(), {});
    }
    const auto& raster = m.raster;
    VertexCache<double>& vertices = *m.vertices;
    const std::vector<Formulation>& accepted = m.accepted;
    // The image judged against: the memo keeps its own (a later image needs it).
    const auto reference = [&](size_t i) { return memo ? ReferenceImage(*m.refs[i]) : std::move(*m.refs[i]); };
    const auto pass = [&](size_t i, CompareResult&& cmp) {
        j.passed = true;
        j.variant = accepted[i].name;
        j.result = std::move(cmp);
        j.reference = reference(i);
        return std::move(j);
    };

    // 1. The reference alone, at the plain tolerance: most images match it,
    //    and then no fp32 spread is needed anywhere.
    shade_missing(scene, m, {0});
    const ReferenceImage& ref0 = *m.refs[0];
    j.reference_ms += reference_time.ms();
    std::vector<CompareResult> cmp(accepted.size());
    std::vector<Conditioning> spreads(accepted.size());
    if (options.estimate_spread) {
        Stopwatch t;
        spreads[0] = spread_at(scene, m, 0, nullptr);
        j.reference_ms += t.ms();
    }
    {
        Stopwatch c;
        cmp[0] = compare_images(student, ref0, tolerance, options.estimate_spread ? &spreads[0] : nullptr);
        j.compare_ms += c.ms();
    }
    if (cmp[0].metrics.passed) return pass(0, std::move(cmp[0]));

    // 2. The accepted variants, first on a sample of pixels: where the
    //    reference fails, a student who wrote a variant matches it. Only the
    //    variants still in the running there, and the closest one, are shaded
    //    in full (sharing the reference's geometry where they only reweigh its
    //    terms) and compared at the plain tolerance. Each keeps its own
    //    undefined operations: a correct shader written as a variant deserves
    //    what the reference gets. A variant the memo holds in full is compared
    //    on the sample as it is (the same candidates, the same values).
    std::vector<bool> full(accepted.size(), false);
    full[0] = true;
    {
        Stopwatch t;
        const Sample sample = screening_pixels(cmp[0], tolerance.lsb);
        std::vector<Formulation> unshaded;
        std::vector<size_t> unshaded_index;
        for (size_t i = 1; i < accepted.size(); ++i)
            if (!m.refs[i]) {
                unshaded.push_back(accepted[i]);
                unshaded_index.push_back(i);
            }
        std::vector<Screened> on_sample(accepted.size() - 1);
        const std::vector<Screened> screened =
            screen(scene, *raster, unshaded, sample, student, tolerance, nullptr, NanOutput::fails, true, vertices);
        for (size_t k = 0; k < unshaded_index.size(); ++k) on_sample[unshaded_index[k] - 1] = screened[k];
        for (size_t i = 1; i < accepted.size(); ++i) {
            if (!m.refs[i] || on_sample[i - 1].all.pixels) continue;
            on_sample[i - 1].all = compare_images(student, *m.refs[i], tolerance, nullptr, NanOutput::fails, &sample.all).metrics;
            on_sample[i - 1].grid = compare_images(student, *m.refs[i], tolerance, nullptr, NanOutput::fails, &sample.grid).metrics;
        }
        const double scale = double(cmp[0].metrics.pixels) / double(std::max<size_t>(1, sample.grid.size()));
        const bool stiff = stiff_where_failing(*raster, sample, [&](const std::vector<uint8_t>& mask) {
            return spread_at(scene, m, 0, &mask);
        });
        size_t closest_on_sample = 0;
        for (size_t i = 0; i < on_sample.size(); ++i) {
            if (closer(on_sample[i].all, on_sample[closest_on_sample].all)) closest_on_sample = i;
            full[i + 1] = stiff || still_running(on_sample[i], tolerance, cmp[0].metrics.failing, scale);
        }
        if (!on_sample.empty()) full[closest_on_sample + 1] = true;
        std::vector<size_t> running;
        for (size_t i = 1; i < accepted.size(); ++i)
            if (full[i]) running.push_back(i);
        shade_missing(scene, m, running);
        j.reference_ms += t.ms();
        Stopwatch c;
        for (size_t i = 1; i < accepted.size(); ++i) {
            if (!full[i]) continue;
            cmp[i] = compare_images(student, *m.refs[i], tolerance);
            if (cmp[i].metrics.passed) {
                j.compare_ms += c.ms();
                return pass(i, std::move(cmp[i]));
            }
        }
        j.compare_ms += c.ms();
    }

    // 3. Where the plain tolerance is not enough, each formulation's own fp32
    //    spread, estimated only at the pixels it fails — and only for the
    //    formulations near enough for the spread to matter (a stiff case's
    //    highlight fails a few hundred pixels, a wrong formulation most of the
    //    object), nearest first.
    size_t nearest_failing = cmp[0].metrics.failing;
    for (size_t i = 0; i < accepted.size(); ++i)
        if (full[i]) nearest_failing = std::min(nearest_failing, cmp[i].metrics.failing);
    std::vector<size_t> near;
    for (size_t i = 0; i < accepted.size(); ++i) {
        if (!full[i]) continue;
        const CompareMetrics& mm = cmp[i].metrics;
        const bool few = double(mm.failing) <= std::max(64.0, kNearFailingFraction * double(mm.judged));
        if (few && mm.failing <= 2 * nearest_failing + 64) near.push_back(i);
    }
    std::sort(near.begin(), near.end(), [&](size_t a, size_t b) { return closer(cmp[a].metrics, cmp[b].metrics); });
    if (near.size() > kMaxNear) near.resize(kMaxNear);
    for (size_t i : near) {
        Stopwatch t;
        const auto mask = failing_candidates(cmp[i], *raster, tolerance.lsb);
        spreads[i] = spread_at(scene, m, i, &mask);
        j.reference_ms += t.ms();
        Stopwatch c;
        cmp[i] = compare_images(student, *m.refs[i], tolerance, &spreads[i]);
        j.compare_ms += c.ms();
        if (cmp[i].metrics.passed) return pass(i, std::move(cmp[i]));
    }

    size_t closest = 0;
    for (size_t i = 1; i < accepted.size(); ++i)
        if (full[i] && closer(cmp[i].metrics, cmp[closest].metrics)) closest = i;
    j.variant = accepted[closest].name;
    j.closest_variant = cmp[closest].metrics;
    if (!options.diagnose) {
        j.result = std::move(cmp[0]);
        j.reference = reference(0);
        return j;
    }

    // 4. The mistake catalogue, on the same rasterisation: screened on a
    //    sample of pixels, then the promising ones in full. The reference
    //    decides where GLSL leaves the result undefined: a mistake that meets
    //    an undefined operation where the reference does not must not excuse
    //    those pixels.
    Stopwatch diagnose_time;
    const Conditioning* reference_spread = spreads[0].spread.empty() ? nullptr : &spreads[0];
    const Sample sample = screening_pixels(cmp[closest], tolerance.lsb);
    const CompareMetrics closest_on_sample =
        compare_images(student, *m.refs[closest], tolerance, spreads[closest].spread.empty() ? nullptr : &spreads[closest],
                       NanOutput::fails, &sample.all)
            .metrics;
    std::vector<Formulation> mistakes = mistake_catalogue(scene.task);
    std::erase_if(mistakes, [&](const Formulation& f) { return light_moved_inside_object(scene, f); });
    // Most mistakes are ruled out on part of the sample (diagnose/bounded_screen.hpp);
    // the few it leaves undecided are screened on the whole of it.
    const ScreenContext context{scene, *raster, student, tolerance, reference_spread, ref0.candidate_undefined, vertices};
    const ScreenBars bars = ScreenBars::half_of(closest_on_sample);
    const std::vector<ScreenVerdict> verdicts = bounded_screen(context, mistakes, sample.all, sample.failing, bars);
    std::vector<Formulation> undecided;
    for (size_t i = 0; i < mistakes.size(); ++i)
        if (verdicts[i] == ScreenVerdict::undecided) undecided.push_back(mistakes[i]);
    const std::vector<Screened> screened = screen(scene, *raster, undecided, sample, student, tolerance,
                                                  reference_spread, NanOutput::matches_nan, false, vertices,
                                                  &ref0.candidate_undefined);
    std::vector<Formulation> promising;
    for (size_t i = 0, k = 0; i < mistakes.size(); ++i) {
        const bool worth = verdicts[i] == ScreenVerdict::undecided ? bars.passed_by(screened[k++].all)
                                                                   : verdicts[i] == ScreenVerdict::worth_a_full_look;
        if (worth) promising.push_back(mistakes[i]);
    }
    std::map<std::string, MistakeMatch> best;  // one entry per name (a mistake may be written with max or clamp)
    // Every pixel in the full comparison's order, as a list: a mistake needs the
    // figures, not the error map and status images (fresh pages per mistake) nor the p99.
    std::vector<uint32_t> every_pixel(size_t(raster->width) * size_t(raster->height));
    std::iota(every_pixel.begin(), every_pixel.end(), 0u);
    for_each_shaded(scene, raster, promising, nullptr, [&](size_t i, ReferenceImage&& shaded) {
        take_reference_undefined(shaded, ref0.candidate_undefined);
        // A mistake such as pow of a negative base predicts NaN: there the student's NaN is a match.
        const CompareResult mc =
            compare_images(student, shaded, tolerance, reference_spread, NanOutput::matches_nan, &every_pixel);
        if (!predicts_enough(mc.metrics, cmp[0].metrics.undefined)) {
            if (std::find(j.unpredicting.begin(), j.unpredicting.end(), promising[i].name) == j.unpredicting.end())
                j.unpredicting.push_back(promising[i].name);
            return;
        }
        MistakeMatch match{promising[i].name, promising[i].description, mc.metrics.rmse, mc.metrics.failing_fraction,
                           promising[i].advice, promising[i].undone_by};
        count_unpredicted_as_failing(match, mc.metrics, cmp[0].metrics.undefined);
        if (!explains(match, j.closest_variant)) return;
        // Unpredicted pixels are not judged, so the RMSE cannot see them: a
        // mistake leaving some out must also be closer by its failing pixels.
        if (unpredicted(mc.metrics, cmp[0].metrics.undefined) > 0 &&
            !(match.failing_fraction <= kExplainRatio * j.closest_variant.failing_fraction))
            return;
        auto it = best.find(match.name);
        if (it == best.end() || match.rmse < it->second.rmse) best[match.name] = match;
    }, &vertices);
    for (auto& [name, match] : best) j.explaining.push_back(std::move(match));
    std::sort(j.explaining.begin(), j.explaining.end(), [](const auto& a, const auto& b) { return a.rmse < b.rmse; });
    j.result = std::move(cmp[0]);
    j.reference = reference(0);
    j.fit = fit_parameters(scene, j.reference, student.shown, tolerance, j.closest_variant.rmse);
    j.diagnose_ms = diagnose_time.ms();
    return j;
}

}  // namespace glint
