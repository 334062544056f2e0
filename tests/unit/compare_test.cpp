// compare/shown_image.hpp and compare/image_compare.hpp on synthetic 4x4 images
// with a hand-built ReferenceImage (no rasterisation involved).
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "compare/image_compare.hpp"
#include "compare/shown_image.hpp"

namespace glint {
namespace {

constexpr int W = 4, H = 4;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

glm::dvec4 lsb(double r, double g, double b) { return {r / 255.0, g / 255.0, b / 255.0, 1.0}; }
const glm::dvec4 kColour = lsb(100, 150, 200);
const glm::dvec4 kOther = lsb(10, 20, 30);

struct PixelSpec {
    Coverage coverage = Coverage::full;
    std::vector<glm::dvec4> candidates{kColour};  // the first is the winner when has_winner
    bool has_winner = true;
    bool background_possible = false;
};

// A reference whose pixels are described by `specs` (row-major, row 0 at the bottom).
ReferenceImage make_reference(const std::vector<PixelSpec>& specs) {
    ReferenceImage ref;
    auto raster = std::make_shared<RasterResult>();
    RasterResult& r = *raster;
    r.width = W;
    r.height = H;
    r.coverage = Image<Coverage>(W, H);
    for (size_t p = 0; p < specs.size(); ++p) {
        const PixelSpec& s = specs[p];
        r.coverage.pixels[p] = s.coverage;
        r.first.push_back(uint32_t(r.candidates.size()));
        for (size_t i = 0; i < s.candidates.size(); ++i) {
            Candidate c;
            c.triangle = uint32_t(i);
            c.depth = 0.5;
            r.candidates.push_back(c);
            ref.candidate_colour.push_back(glm::dvec3(s.candidates[i]));
        }
        r.has_winner.push_back(s.has_winner);
        r.background_possible.push_back(s.background_possible);
    }
    r.first.push_back(uint32_t(r.candidates.size()));
    ref.raster = std::move(raster);
    return ref;
}

std::vector<PixelSpec> all_full() { return std::vector<PixelSpec>(W * H); }

// The student's output: the reference's exact image, as raw floats and as shown bytes.
using Student = StudentImage;
void set_pixel(Student& s, size_t p, const glm::dvec4& c) {
    s.raw.pixels[p] = glm::vec4(c);
    s.shown.pixels[p] = {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b), 255};
}
Student matching(const ReferenceImage& ref) {
    Student s{FloatImage(W, H), Rgba8Image(W, H)};
    const DoubleImage exact = exact_image(ref);
    for (size_t p = 0; p < exact.size(); ++p) set_pixel(s, p, exact.pixels[p]);
    return s;
}

TEST(CompareImages, IdenticalImagesPass) {
    const ReferenceImage ref = make_reference(all_full());
    const Student s = matching(ref);
    const CompareMetrics m = compare_images(s, ref, Tolerance{}).metrics;
    EXPECT_EQ(m.pixels, 16u);
    EXPECT_EQ(m.full, 16u);
    EXPECT_EQ(m.failing, 0u);
    EXPECT_NEAR(m.max_error, 0.0, 1e-9);
    EXPECT_NEAR(m.rmse, 0.0, 1e-9);
    EXPECT_EQ(m.nan_inf, 0u);
    EXPECT_TRUE(m.first_failures.empty());
    EXPECT_TRUE(m.passed);
}

TEST(CompareImages, OneFullPixelOffByThree) {
    const ReferenceImage ref = make_reference(all_full());
    Student s = matching(ref);
    s.shown.at(1, 0) = {103, 153, 203, 255};  // bottom row, second column
    const CompareResult result = compare_images(s, ref, Tolerance{1.0, 0, 1.0 / 16.0});
    const CompareMetrics& m = result.metrics;
    EXPECT_EQ(m.failing, 1u);
    EXPECT_EQ(m.full_failing, 1u);
    EXPECT_NEAR(m.max_error, 3.0, 1e-9);
    EXPECT_NEAR(m.p99_error, 3.0, 1e-9);  // the 16th of 16 sorted errors
    // Three channels off by 3 in one of 16 pixels: sqrt(3 * 9 / (3 * 16)) = 0.75.
    EXPECT_NEAR(m.rmse, 0.75, 1e-9);
    EXPECT_DOUBLE_EQ(m.failing_fraction, 1.0 / 16.0);
    EXPECT_FALSE(m.passed);
    ASSERT_EQ(m.first_failures.size(), 1u);
    const PixelReport& f = m.first_failures[0];
    EXPECT_EQ(f.x, 1);
    EXPECT_EQ(f.y, 3);  // counted from the top: H - 1 - 0
    EXPECT_NEAR(f.expected.r, 100.0, 1e-9);
    EXPECT_NEAR(f.expected.b, 200.0, 1e-9);
    EXPECT_EQ(f.actual.r, 103.0);
    EXPECT_EQ(f.actual.g, 153.0);
    EXPECT_NEAR(f.error, 3.0, 1e-9);
    EXPECT_EQ(f.coverage, "full");
    EXPECT_NEAR(result.error_map.at(1, 0), 3.0, 1e-9);
    EXPECT_NEAR(result.error_map.at(0, 0), 0.0, 1e-9);
}

TEST(CompareImages, OneChannelOffRmse) {
    const ReferenceImage ref = make_reference(all_full());
    Student s = matching(ref);
    s.shown.at(3, 3).g = 154;  // +4 in green only
    const CompareMetrics m = compare_images(s, ref, Tolerance{}).metrics;
    EXPECT_NEAR(m.rmse, std::sqrt(16.0 / 48.0), 1e-9);
    EXPECT_NEAR(m.max_error, 4.0, 1e-9);
    ASSERT_EQ(m.first_failures.size(), 1u);
    EXPECT_EQ(m.first_failures[0].y, 0);  // top row
}

TEST(CompareImages, ErrorWithinToleranceAndFailingPixelAllowance) {
    const ReferenceImage ref = make_reference(all_full());
    Student s = matching(ref);
    s.shown.at(0, 0).r = 101;  // 1 LSB: within the default tolerance
    s.shown.at(2, 1).r = 110;  // 10 LSB: fails
    const CompareMetrics strict = compare_images(s, ref, Tolerance{1.0, 0, 1.0 / 16.0}).metrics;
    EXPECT_EQ(strict.failing, 1u);
    EXPECT_FALSE(strict.passed);
    const CompareMetrics lenient = compare_images(s, ref, Tolerance{1.0, 1, 1.0 / 16.0}).metrics;
    EXPECT_EQ(lenient.failing, 1u);
    EXPECT_TRUE(lenient.passed);
}

TEST(CompareImages, PartialPixelMayTakeAnotherCandidate) {
    auto specs = all_full();
    specs[2 * W + 2] = {Coverage::partial, {kColour, kOther}, true, false};
    const ReferenceImage ref = make_reference(specs);
    Student s = matching(ref);
    set_pixel(s, 2 * W + 2, kOther);  // the non-winner's colour
    const CompareMetrics m = compare_images(s, ref, Tolerance{}).metrics;
    EXPECT_EQ(m.partial, 1u);
    EXPECT_EQ(m.full, 15u);
    EXPECT_EQ(m.failing, 0u);
    EXPECT_EQ(m.partial_exact_differs, 1u);
    EXPECT_TRUE(m.passed);
}

TEST(CompareImages, PartialPixelMayStayBackground) {
    auto specs = all_full();
    specs[1] = {Coverage::partial, {kColour}, true, true};
    const ReferenceImage ref = make_reference(specs);
    Student s = matching(ref);
    set_pixel(s, 1, kBackground);
    const CompareMetrics m = compare_images(s, ref, Tolerance{}).metrics;
    EXPECT_EQ(m.failing, 0u);
    EXPECT_EQ(m.partial_exact_differs, 1u);
    EXPECT_TRUE(m.passed);
}

TEST(CompareImages, BackgroundFailsWhereItIsNotPossible) {
    auto specs = all_full();
    specs[1] = {Coverage::partial, {kColour, kOther}, true, false};
    const ReferenceImage ref = make_reference(specs);
    Student s = matching(ref);
    set_pixel(s, 1, kBackground);
    const CompareMetrics m = compare_images(s, ref, Tolerance{}).metrics;
    EXPECT_EQ(m.failing, 1u);
    EXPECT_EQ(m.partial_exact_differs, 0u);
    ASSERT_EQ(m.first_failures.size(), 1u);
    EXPECT_EQ(m.first_failures[0].coverage, "partial");
    // Nearest allowed value is kOther (10,20,30): max channel distance 30.
    EXPECT_NEAR(m.first_failures[0].error, 30.0, 1e-9);
}

TEST(CompareImages, FullPixelMustMatchItsWinner) {
    auto specs = all_full();
    specs[5] = {Coverage::full, {kColour, kOther}, true, false};
    const ReferenceImage ref = make_reference(specs);
    Student s = matching(ref);
    set_pixel(s, 5, kOther);
    EXPECT_EQ(compare_images(s, ref, Tolerance{}).metrics.failing, 1u);
}

TEST(CompareImages, UncoveredPixelMustBeBackground) {
    auto specs = all_full();
    specs[0] = {Coverage::none, {}, false, true};
    const ReferenceImage ref = make_reference(specs);
    Student s = matching(ref);
    EXPECT_EQ(compare_images(s, ref, Tolerance{}).metrics.failing, 0u);
    set_pixel(s, 0, kColour);
    const CompareMetrics m = compare_images(s, ref, Tolerance{}).metrics;
    EXPECT_EQ(m.none, 1u);
    EXPECT_EQ(m.failing, 1u);
    ASSERT_EQ(m.first_failures.size(), 1u);
    EXPECT_EQ(m.first_failures[0].coverage, "none");
    EXPECT_NEAR(m.first_failures[0].error, 200.0, 1e-9);
}

TEST(CompareImages, NaNInRawOutputFails) {
    const ReferenceImage ref = make_reference(all_full());
    Student s = matching(ref);
    s.raw.at(3, 2).g = float(kNaN);  // the shown bytes still match: the raw value decides
    const CompareResult result = compare_images(s, ref, Tolerance{1.0, 100, 1.0 / 16.0});
    EXPECT_EQ(result.metrics.nan_inf, 1u);
    EXPECT_EQ(result.metrics.failing, 1u);
    EXPECT_FALSE(result.metrics.passed);  // not even an allowance of 100 failing pixels lets NaN pass
    EXPECT_TRUE(std::isnan(result.error_map.at(3, 2)));
}

TEST(CompareImages, InfInRawOutputFails) {
    const ReferenceImage ref = make_reference(all_full());
    Student s = matching(ref);
    s.raw.at(0, 0).r = std::numeric_limits<float>::infinity();
    const CompareMetrics m = compare_images(s, ref, Tolerance{}).metrics;
    EXPECT_EQ(m.nan_inf, 1u);
    EXPECT_FALSE(m.passed);
}

TEST(ShownImage, QuantisesWithRoundToNearestAndClamps) {
    FloatImage raw(4, 2, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    raw.at(0, 0) = {0.5f, 1.5f, -0.25f, 1.0f};
    raw.at(1, 0) = {float(kNaN), 0.2f, 1.0f, 1.0f};
    raw.at(2, 0) = {100.0f / 255.0f, 0.499f / 255.0f, 0.501f / 255.0f, 1.0f};
    const Rgba8Image shown = shown_image(raw);
    ASSERT_EQ(shown.width, 4);
    ASSERT_EQ(shown.height, 2);
    EXPECT_EQ(shown.at(0, 0).r, 128);  // 127.5 rounds up
    EXPECT_EQ(shown.at(0, 0).g, 255);  // above 1 clamps
    EXPECT_EQ(shown.at(0, 0).b, 0);    // negative clamps
    EXPECT_EQ(shown.at(0, 0).a, 255);
    EXPECT_EQ(shown.at(1, 0).r, 0);    // NaN -> 0
    EXPECT_EQ(shown.at(1, 0).g, 51);   // 0.2 * 255 = 51
    EXPECT_EQ(shown.at(1, 0).b, 255);
    EXPECT_EQ(shown.at(2, 0).r, 100);
    EXPECT_EQ(shown.at(2, 0).g, 0);
    EXPECT_EQ(shown.at(2, 0).b, 1);
    EXPECT_EQ(shown.at(3, 1).r, 0);
    EXPECT_EQ(shown.at(3, 1).a, 255);
}

TEST(ShownImage, ToUnorm8) {
    EXPECT_EQ(to_unorm8(0.5), 128);
    EXPECT_EQ(to_unorm8(1.0), 255);
    EXPECT_EQ(to_unorm8(7.0), 255);
    EXPECT_EQ(to_unorm8(-1.0), 0);
    EXPECT_EQ(to_unorm8(kNaN), 0);
    EXPECT_EQ(to_unorm8(1.0 / 255.0), 1);
}

TEST(ScanRaw, CountsEachAnomalyOncePerPixel) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    FloatImage raw(8, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    raw.at(0, 0) = {-0.1f, -0.2f, 0.5f, 1.0f};  // negative (two channels, one pixel)
    raw.at(1, 0) = {1.2f, 0.0f, 0.0f, 1.0f};    // above one
    raw.at(2, 0) = {0.0f, 3.0f, 0.0f, 1.0f};    // above one
    raw.at(3, 0) = {nan, 0.0f, 0.0f, 1.0f};     // NaN
    raw.at(4, 0) = {0.0f, 0.0f, inf, 1.0f};     // Inf, not counted as above one
    raw.at(5, 0) = {0.5f, 0.5f, 0.5f, 0.5f};    // alpha != 1
    raw.at(6, 0) = {1.0f, 0.0f, 1.0f, 1.0f};    // exactly 0 and 1 are fine
    const RawAnomalies a = scan_raw(raw);
    EXPECT_EQ(a.negative, 1u);
    EXPECT_EQ(a.above_one, 2u);
    EXPECT_EQ(a.nan, 1u);
    EXPECT_EQ(a.inf, 1u);
    EXPECT_EQ(a.alpha_not_one, 1u);
    EXPECT_TRUE(a.any());
}

TEST(ScanRaw, CleanImageHasNoAnomalies) {
    const RawAnomalies a = scan_raw(FloatImage(3, 3, glm::vec4(0.25f, 0.0f, 1.0f, 1.0f)));
    EXPECT_FALSE(a.any());
}

}  // namespace
}  // namespace glint
