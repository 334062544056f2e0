#include "diagnose/bounded_screen.hpp"

#include <algorithm>
#include <cmath>

#include "diagnose/compact_sample.hpp"
#include "reference/undefined_ops.hpp"

namespace glint {

void take_reference_undefined(ReferenceImage& shaded, const std::vector<uint8_t>& reference_undefined) {
    std::vector<uint8_t> own = std::move(shaded.candidate_undefined);
    shaded.candidate_undefined = reference_undefined;
    const size_t n = std::min(own.size(), shaded.candidate_undefined.size());
    for (size_t c = 0; c < n; ++c) shaded.candidate_undefined[c] |= uint8_t(own[c] & kRoundingDecides);
}

namespace {

// After the first chunk (as long as the failing bar, before which nothing can
// be ruled out), the sample is taken a sixteenth at a time: a chunk costs each
// geometry still in the running one more evaluation's overhead.
constexpr size_t kChunksAfterTheFirst = 16;
// Relative: the same squared errors summed chunk by chunk round a little
// differently from one sum, so a figure this close to its bar decides nothing.
constexpr double kRounding = 1e-9;
// compare_images' RMSE is over the three colour channels of the judged pixels.
constexpr double kChannels = 3.0;

// One mistake's figures so far: exact counts, and the squared errors' sum.
struct Sums {
    size_t failing = 0, judged = 0;
    double squared = 0.0;
    void add(const CompareMetrics& m) {
        failing += m.failing;
        judged += m.judged;
        squared += m.rmse * m.rmse * kChannels * double(m.judged);
    }
};

// The failing pixels first, then the rest, each in the sample's order.
std::vector<uint32_t> failing_first(const std::vector<uint32_t>& pixels, const std::vector<uint32_t>& failing) {
    std::vector<uint32_t> order = failing;
    order.reserve(pixels.size());
    size_t f = 0;
    for (uint32_t p : pixels) {
        if (f < failing.size() && failing[f] == p) ++f;
        else order.push_back(p);
    }
    return order;
}

// Past both bars whatever the rest of the sample holds: the failing fraction
// can only grow, and the RMSE is at least the squared sum over every pixel.
bool past_both_bars(const Sums& s, double pixels, const ScreenBars& bars) {
    const bool failing = double(s.failing) / pixels > bars.failing_fraction * (1.0 + kRounding);
    const double squared_bar = kChannels * pixels * bars.rmse * bars.rmse * (1.0 + kRounding);
    return failing && s.squared * (1.0 - kRounding) > squared_bar;
}

// Compared on every pixel: judge()'s worth_a_full_look() on these figures,
// the failing fraction computed as compare_images computes it.
ScreenVerdict decided(const Sums& s, double pixels, const ScreenBars& bars) {
    if (double(s.failing) / pixels <= bars.failing_fraction) return ScreenVerdict::worth_a_full_look;
    const double rmse = s.judged ? std::sqrt(s.squared / (kChannels * double(s.judged))) : 0.0;
    if (rmse <= bars.rmse * (1.0 - kRounding)) return ScreenVerdict::worth_a_full_look;
    if (rmse > bars.rmse * (1.0 + kRounding)) return ScreenVerdict::ruled_out;
    return ScreenVerdict::undecided;  // also where a bar is NaN
}

}  // namespace

std::vector<ScreenVerdict> bounded_screen(const ScreenContext& context, std::span<const Formulation> mistakes,
                                          const std::vector<uint32_t>& pixels, const std::vector<uint32_t>& failing,
                                          const ScreenBars& bars) {
    std::vector<ScreenVerdict> out(mistakes.size(), ScreenVerdict::undecided);
    // A per-vertex stage evaluates every vertex of the mesh again for each chunk: not worth it.
    std::vector<size_t> running;
    for (size_t i = 0; i < mistakes.size(); ++i)
        if (mistakes[i].stage_for(context.scene.task) != EvaluationStage::per_vertex) running.push_back(i);
    if (running.empty() || pixels.empty()) return out;
    const std::vector<uint32_t> order = failing_first(pixels, failing);
    const double n = double(order.size());
    std::vector<Sums> sums(mistakes.size());
    const size_t first = std::min(order.size(), size_t(std::ceil(bars.failing_fraction * n)) + 1);
    const size_t step = std::max<size_t>(1, order.size() / kChunksAfterTheFirst);
    for (size_t begin = 0, end = first; begin < order.size() && !running.empty();
         begin = end, end = std::min(order.size(), end + step)) {
        const std::vector<uint32_t> chunk(order.begin() + long(begin), order.begin() + long(end));
        const CompactSample compact = compact_sample(context.raster, context.student, chunk);
        Conditioning spread;
        if (context.spread) spread.spread = compact.gather(context.spread->spread);
        const std::vector<uint8_t> undefined = compact.gather(context.reference_undefined);
        std::vector<Formulation> now;
        now.reserve(running.size());
        for (size_t i : running) now.push_back(mistakes[i]);
        for_each_shaded(
            context.scene, compact.raster, now, nullptr,
            [&](size_t j, ReferenceImage&& shaded) {
                take_reference_undefined(shaded, undefined);
                sums[running[j]].add(compare_images(compact.student, shaded, context.tolerance,
                                                    context.spread ? &spread : nullptr, NanOutput::matches_nan,
                                                    &compact.all)
                                         .metrics);
            },
            &context.cache);
        std::erase_if(running, [&](size_t i) {
            if (!past_both_bars(sums[i], n, bars)) return false;
            out[i] = ScreenVerdict::ruled_out;
            return true;
        });
    }
    for (size_t i : running) out[i] = decided(sums[i], n, bars);
    return out;
}

}  // namespace glint
