// compare/image_compare.hpp with conditioning and undefined masks: a candidate's
// fp32 spread widens its tolerance; a spread beyond half the range, or an
// undefined operation in the reference, leaves the pixel without a verdict.
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "compare/image_compare.hpp"
#include "reference/undefined_ops.hpp"

namespace glint {
namespace {

constexpr int W = 2, H = 2;

glm::dvec4 lsb(double v) { return {v / 255.0, v / 255.0, v / 255.0, 1.0}; }

// Four full pixels, one candidate each, all of value 100 LSB.
ReferenceImage four_full_pixels() {
    ReferenceImage ref;
    auto raster = std::make_shared<RasterResult>();
    raster->width = W;
    raster->height = H;
    raster->coverage = Image<Coverage>(W, H, Coverage::full);
    for (uint32_t p = 0; p < W * H; ++p) {
        raster->first.push_back(p);
        raster->candidates.push_back(Candidate{p, 0.5, {1.0, 0.0, 0.0}});
        raster->has_winner.push_back(1);
        raster->background_possible.push_back(0);
        ref.candidate_colour.push_back(glm::dvec3(lsb(100)));
        ref.candidate_undefined.push_back(0);
    }
    raster->first.push_back(W * H);
    ref.raster = raster;
    return ref;
}

struct Output : StudentImage {
    Output()
        : StudentImage{FloatImage(W, H, glm::vec4(100.0f / 255.0f, 100.0f / 255.0f, 100.0f / 255.0f, 1.0f)),
                       Rgba8Image(W, H, Rgba8{100, 100, 100, 255})} {}
    void set(int x, int y, uint8_t v) {
        shown.at(x, y) = {v, v, v, 255};
        raw.at(x, y) = glm::vec4(v / 255.0f, v / 255.0f, v / 255.0f, 1.0f);
    }
};

TEST(ConditionedCompare, SpreadWidensThatCandidatesTolerance) {
    const ReferenceImage ref = four_full_pixels();
    Output out;
    out.set(0, 0, 104);  // 4 LSB off
    Conditioning cond;
    cond.spread.assign(W * H, 0.0f);
    EXPECT_EQ(compare_images(out, ref, Tolerance{}, &cond).metrics.failing, 1u);
    cond.spread[0] = 3.5f;  // 1 LSB + 3.5 LSB of fp32 spread covers 4 LSB
    const CompareMetrics m = compare_images(out, ref, Tolerance{}, &cond).metrics;
    EXPECT_EQ(m.failing, 0u);
    EXPECT_TRUE(m.passed);
    EXPECT_FLOAT_EQ(float(m.max_spread), 3.5f);
    cond.spread[0] = 2.5f;  // not enough
    EXPECT_EQ(compare_images(out, ref, Tolerance{}, &cond).metrics.failing, 1u);
}

TEST(ConditionedCompare, IllConditionedPixelGetsNoVerdict) {
    const ReferenceImage ref = four_full_pixels();
    Output out;
    out.set(1, 0, 250);
    Conditioning cond;
    cond.spread.assign(W * H, 0.0f);
    cond.spread[1] = 200.0f;  // beyond half the range
    const CompareResult r = compare_images(out, ref, Tolerance{}, &cond);
    EXPECT_EQ(r.metrics.ill_conditioned, 1u);
    EXPECT_EQ(r.metrics.failing, 0u);
    EXPECT_EQ(r.metrics.judged, size_t(W * H - 1));
    EXPECT_EQ(r.status.at(1, 0), PixelStatus::ill_conditioned);
    EXPECT_EQ(stability_text(r.metrics).substr(0, 6), "stable");
    EXPECT_NE(stability_text(r.metrics).find("; 1 ill-conditioned pixels"), std::string::npos);
}

TEST(ConditionedCompare, UndefinedPixelGetsNoVerdictAndNamesTheOperation) {
    ReferenceImage ref = four_full_pixels();
    ref.candidate_undefined[2] = kPowUndefined;
    Output out;
    out.set(0, 1, 0);
    out.raw.at(0, 1) = glm::vec4(std::numeric_limits<float>::quiet_NaN());  // NaN where GLSL is undefined: no failure
    const CompareResult r = compare_images(out, ref, Tolerance{});
    EXPECT_EQ(r.metrics.undefined, 1u);
    EXPECT_EQ(r.metrics.nan_inf, 0u);
    EXPECT_TRUE(r.metrics.passed);
    EXPECT_EQ(r.status.at(0, 1), PixelStatus::undefined);
    EXPECT_NE(undefined_ops_text(r.metrics.undefined_ops).find("pow"), std::string::npos);
}

TEST(ConditionedCompare, NanWhereTheReferenceIsDefinedFails) {
    const ReferenceImage ref = four_full_pixels();
    Output out;
    out.raw.at(1, 1) = glm::vec4(std::numeric_limits<float>::quiet_NaN());
    out.shown.at(1, 1) = {0, 0, 0, 255};
    const CompareMetrics m = compare_images(out, ref, Tolerance{}).metrics;
    EXPECT_EQ(m.nan_inf, 1u);
    EXPECT_FALSE(m.passed);
}

TEST(ConditionedCompare, MistakePredictingNanMatchesNanOutput) {
    ReferenceImage mistake = four_full_pixels();
    mistake.candidate_colour[3] = glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    Output out;
    out.raw.at(1, 1) = glm::vec4(std::numeric_limits<float>::quiet_NaN());
    out.shown.at(1, 1) = {0, 0, 0, 255};
    EXPECT_TRUE(compare_images(out, mistake, Tolerance{}, nullptr, NanOutput::matches_nan).metrics.passed);
    EXPECT_FALSE(compare_images(out, mistake, Tolerance{}, nullptr, NanOutput::fails).metrics.passed);
}

}  // namespace
}  // namespace glint
