// diagnose/judge.hpp's explains(): when a catalogue mistake's image is close
// enough to the student's to name it. Both of its rules, each side of each
// boundary, on figures written by hand (no image, no GL). The figures are
// powers of two where a boundary is a product, so "at" is exactly at.
#include <gtest/gtest.h>

#include "diagnose/judge.hpp"

namespace glint {
namespace {

MistakeMatch mistake(double rmse, double failing_fraction) { return {"m", "", rmse, failing_fraction, "", {}}; }

CompareMetrics closest(double rmse, double failing_fraction, size_t failing) {
    CompareMetrics m;
    m.rmse = rmse;
    m.failing_fraction = failing_fraction;
    m.failing = failing;
    return m;
}

// The failing-fraction rule is kept out of the RMSE tests: the mistake fails
// everywhere.
TEST(Explains, ByRmseAtFourTimesCloser) {
    const CompareMetrics c = closest(8.0, 1.0, 1000);
    EXPECT_TRUE(explains(mistake(2.0, 1.0), c));
    EXPECT_FALSE(explains(mistake(2.01, 1.0), c));
}

TEST(Explains, ByRmseOnlyWithinThreeLsb) {
    const CompareMetrics c = closest(100.0, 1.0, 1000);
    EXPECT_TRUE(explains(mistake(3.0, 1.0), c));
    EXPECT_FALSE(explains(mistake(3.01, 1.0), c));  // far more than 4x closer, but not close
}

// The RMSE rule is kept out of the pixel tests: the mistake's RMSE is more
// than a quarter of the closest variant's.
TEST(Explains, ByPixelsBelowTwoPercent) {
    const CompareMetrics c = closest(1.0, 0.5, 1000);
    EXPECT_TRUE(explains(mistake(0.5, 0.02), c));
    EXPECT_FALSE(explains(mistake(0.5, 0.0201), c));
}

TEST(Explains, ByPixelsAtFourTimesFewerFailing) {
    const CompareMetrics c = closest(1.0, 0.0625, 1000);
    EXPECT_TRUE(explains(mistake(0.5, 0.015625), c));
    EXPECT_FALSE(explains(mistake(0.5, 0.0157), c));
}

TEST(Explains, ByPixelsNeedsEnoughFailingPixelsOfTheClosest) {
    EXPECT_TRUE(explains(mistake(0.5, 0.001), closest(1.0, 0.5, kExplainMinFailingPixels)));
    EXPECT_FALSE(explains(mistake(0.5, 0.001), closest(1.0, 0.5, kExplainMinFailingPixels - 1)));
}

TEST(Explains, ByPixelsNeedsTheRmseAFifthLower) {
    const CompareMetrics c = closest(1.0, 0.5, 1000);
    EXPECT_TRUE(explains(mistake(0.8, 0.001), c));
    EXPECT_FALSE(explains(mistake(0.81, 0.001), c));
}

TEST(Explains, EitherRuleSuffices) {
    // Far off by pixels, close by RMSE; and the other way round.
    EXPECT_TRUE(explains(mistake(1.0, 0.9), closest(4.0, 0.9, 5)));
    EXPECT_TRUE(explains(mistake(0.6, 0.0), closest(0.875, 0.1, 100)));
    EXPECT_FALSE(explains(mistake(1.0, 0.9), closest(3.0, 0.9, 5)));
}

}  // namespace
}  // namespace glint
