#include "diagnose/compact_sample.hpp"

#include <stdexcept>

namespace glint {

CompactSample compact_sample(const RasterResult& r, const StudentImage& student, const std::vector<uint32_t>& pixels) {
    const int n = int(pixels.size());
    auto raster = std::make_shared<RasterResult>();
    raster->width = n;
    raster->height = 1;
    raster->coverage = Image<Coverage>(n, 1);
    raster->first.reserve(pixels.size() + 1);
    raster->has_winner.reserve(pixels.size());
    raster->background_possible.reserve(pixels.size());
    CompactSample s;
    s.student.raw = FloatImage(n, 1);
    s.student.shown = Rgba8Image(n, 1);
    s.all.reserve(pixels.size());
    const int W = r.width;
    for (int i = 0; i < n; ++i) {
        const uint32_t p = pixels[size_t(i)];
        const int x = int(p % uint32_t(W)), y = int(p / uint32_t(W));
        raster->coverage.pixels[size_t(i)] = r.coverage.at(x, y);
        raster->first.push_back(uint32_t(raster->candidates.size()));
        raster->has_winner.push_back(r.has_winner[p]);
        raster->background_possible.push_back(r.background_possible[p]);
        for (uint32_t c = r.first[p]; c < r.first[p + 1]; ++c) {
            raster->candidates.push_back(r.candidates[c]);
            s.full_candidate.push_back(c);
        }
        s.student.raw.pixels[size_t(i)] = student.raw.at(x, y);
        s.student.shown.pixels[size_t(i)] = student.shown.at(x, y);
        s.all.push_back(uint32_t(i));
    }
    raster->first.push_back(uint32_t(raster->candidates.size()));
    s.raster = std::move(raster);
    return s;
}

std::vector<uint32_t> compact_positions(const std::vector<uint32_t>& pixels, const std::vector<uint32_t>& subset) {
    std::vector<uint32_t> out;
    out.reserve(subset.size());
    size_t i = 0;
    for (uint32_t p : subset) {
        while (i < pixels.size() && pixels[i] != p) ++i;
        if (i == pixels.size()) throw std::logic_error("compact_positions: not a subsequence of the sample");
        out.push_back(uint32_t(i++));
    }
    return out;
}

}  // namespace glint
