#pragma once
// A sample of a case's pixels as an image of its own: the sampled pixels side
// by side in one row, with their candidates and the student's values there.
// Screening dozens of formulations on a sample of a few thousand pixels then
// shades, allocates and scans only those pixels' candidates, not arrays the
// size of the whole rasterisation per formulation (at 512² that was most of a
// failing check's diagnosis, and its fresh pages). Each sampled pixel keeps
// its candidates (triangle and weights) and its coverage, so a formulation
// shaded on the compact raster gives each of them the colour it gives on the
// full one, and a comparison on the compact image the full one's figures on
// the sample (the pixels are visited in the sample's order).
#include <cstdint>
#include <memory>
#include <vector>

#include "compare/student_image.hpp"
#include "reference/rasteriser.hpp"
#include "reference/reference_renderer.hpp"

namespace glint {

struct CompactSample {
    std::shared_ptr<const RasterResult> raster;  // width = the sample's size, height 1
    StudentImage student;                        // the student's raw and shown values at the sample
    std::vector<uint32_t> full_candidate;        // compact candidate -> the full raster's candidate
    std::vector<uint32_t> all;                   // 0 .. size-1: every pixel of the compact image

    // Per-candidate data of the full raster (undefined operations, spreads) at the compact candidates.
    template <typename T>
    std::vector<T> gather(const std::vector<T>& full) const {
        std::vector<T> out;
        if (full.empty()) return out;
        out.reserve(full_candidate.size());
        for (uint32_t c : full_candidate) out.push_back(full[c]);
        return out;
    }
};

// `pixels`: indices y * width + x into the full image, in the order a
// comparison visits them.
CompactSample compact_sample(const RasterResult& raster, const StudentImage& student,
                             const std::vector<uint32_t>& pixels);

// Where each of `subset` (a subsequence of the pixels the sample was made
// from, e.g. its grid) sits in the compact image.
std::vector<uint32_t> compact_positions(const std::vector<uint32_t>& pixels, const std::vector<uint32_t>& subset);

}  // namespace glint
