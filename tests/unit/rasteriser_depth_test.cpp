// The rasteriser's depth order at a pixel that several layers reach: the
// nearest fragment wins, the earlier draw on a tie of the 24-bit depth, and a
// partial pixel lists its candidates nearest first, up to the first layer that
// certainly covers the sample. Layers drawn out of depth order make the sort
// do the work (rasteriser.cpp's resolve_rows).
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "reference/rasteriser.hpp"

namespace glint {
namespace {

constexpr int kSize = 8;

// A quad from clip x = left to right over the whole height, at clip depth z.
struct Layer {
    double left, right, z;
};

// The layer's two triangles, appended to `in` in draw order. Returns its first triangle.
uint32_t add_quad(RasterInput& in, const Layer& l) {
    const auto first = uint32_t(in.clip.size());
    for (const auto& [x, y] : {std::pair{l.left, -2.0}, {l.right, -2.0}, {l.right, 2.0}, {l.left, 2.0}})
        in.clip.emplace_back(x, y, l.z, 1.0);
    for (const uint32_t v : {0u, 1u, 2u, 0u, 2u, 3u}) in.indices.push_back(first + v);
    return uint32_t(in.indices.size() / 3 - 2);
}

RasterInput image() {
    RasterInput in;
    in.width = in.height = kSize;
    return in;
}

bool of_quad(uint32_t triangle, uint32_t quad) { return triangle == quad || triangle == quad + 1; }

TEST(RasteriserDepth, TheNearestLayerWinsWhateverTheDrawOrder) {
    RasterInput in = image();
    const uint32_t far = add_quad(in, {-2.0, 2.0, 0.5});
    const uint32_t middle = add_quad(in, {-2.0, 2.0, 0.0});
    const uint32_t near = add_quad(in, {-2.0, 2.0, -0.2});
    const uint32_t behind = add_quad(in, {-2.0, 2.0, 0.9});
    const RasterResult r = rasterise(in);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const size_t p = r.pixel(x, y);
            ASSERT_TRUE(r.has_winner[p]);
            const uint32_t winner = r.candidates[r.first[p]].triangle;
            EXPECT_TRUE(of_quad(winner, near)) << x << "," << y << ": " << winner;
            EXPECT_FALSE(of_quad(winner, far) || of_quad(winner, middle) || of_quad(winner, behind));
            // The near layer covers every sample: nothing behind it is a candidate.
            for (uint32_t c = r.first[p]; c < r.first[p + 1]; ++c) EXPECT_TRUE(of_quad(r.candidates[c].triangle, near));
        }
}

TEST(RasteriserDepth, OnATieTheEarlierDrawWins) {
    for (const bool a_first : {true, false}) {
        RasterInput in = image();
        add_quad(in, {-2.0, 2.0, 0.5});
        uint32_t a = 0, b = 0;
        if (a_first) {
            a = add_quad(in, {-2.0, 2.0, -0.2});
            b = add_quad(in, {-2.0, 2.0, -0.2});
        } else {
            b = add_quad(in, {-2.0, 2.0, -0.2});
            a = add_quad(in, {-2.0, 2.0, -0.2});
        }
        const RasterResult r = rasterise(in);
        const size_t p = r.pixel(2, 5);
        ASSERT_TRUE(r.has_winner[p]);
        const uint32_t winner = r.candidates[r.first[p]].triangle;
        EXPECT_TRUE(of_quad(winner, a_first ? a : b))
            << "drawn first: " << (a_first ? "a" : "b") << ", won: " << winner;
    }
}

TEST(RasteriserDepth, APartialPixelListsItsLayersNearestFirst) {
    RasterInput in = image();
    // A near quad whose right edge passes 0.012 px right of column 3's centre
    // (window x 3.51): column 3 is partial there. Behind it, drawn before and
    // after it, a far and a middle layer covering the whole image (reaching
    // past it unevenly, so that no diagonal of theirs comes near columns 3 and 4).
    const double edge = 3.51 / (0.5 * kSize) - 1.0;
    const uint32_t far = add_quad(in, {-2.0, 3.0, 0.6});
    const uint32_t near = add_quad(in, {-2.0, edge, -0.3});
    const uint32_t middle = add_quad(in, {-2.0, 3.0, 0.1});
    const RasterResult r = rasterise(in);
    for (int y = 0; y < kSize; ++y) {
        const size_t p = r.pixel(3, y);
        EXPECT_EQ(r.coverage.at(3, y), Coverage::partial);
        ASSERT_TRUE(r.has_winner[p]);
        ASSERT_EQ(r.first[p + 1] - r.first[p], 2u) << "row " << y;
        EXPECT_TRUE(of_quad(r.candidates[r.first[p]].triangle, near));
        // The middle layer certainly covers the sample: the far one is hidden.
        EXPECT_TRUE(of_quad(r.candidates[r.first[p] + 1].triangle, middle));
        EXPECT_LT(r.candidates[r.first[p]].depth, r.candidates[r.first[p] + 1].depth);
        // One column right the near quad is out of reach: the middle layer alone.
        const size_t q = r.pixel(4, y);
        EXPECT_EQ(r.coverage.at(4, y), Coverage::full);
        EXPECT_TRUE(of_quad(r.candidates[r.first[q]].triangle, middle));
        EXPECT_FALSE(of_quad(r.candidates[r.first[q]].triangle, far));
    }
}

}  // namespace
}  // namespace glint
