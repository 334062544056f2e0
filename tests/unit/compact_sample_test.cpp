// diagnose/compact_sample.hpp: a sample of pixels as an image of its own must
// give every formulation the figures the full image gives it on the sample —
// the screening of the mistake catalogue reads them, and a screened-out mistake
// is never looked at again, so any difference could move a diagnosis.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "compare/image_compare.hpp"
#include "diagnose/compact_sample.hpp"
#include "reference/formulation.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/task.hpp"
#include "test_support.hpp"

namespace glint {
namespace {

// A student's image that is some other formulation's, with a few pixels off
// (NaN in one), so the figures have failing pixels, partial pixels and a NaN to count.
StudentImage student_from(const ReferenceImage& ref) {
    const DoubleImage exact = exact_image(ref);
    StudentImage s{FloatImage(exact.width, exact.height), Rgba8Image(exact.width, exact.height)};
    for (size_t p = 0; p < exact.size(); ++p) {
        const glm::dvec4 c = exact.pixels[p];
        s.raw.pixels[p] = glm::vec4(c);
        s.shown.pixels[p] = Rgba8{uint8_t(std::lround(std::clamp(c.r, 0.0, 1.0) * 255.0)),
                                  uint8_t(std::lround(std::clamp(c.g, 0.0, 1.0) * 255.0)),
                                  uint8_t(std::lround(std::clamp(c.b, 0.0, 1.0) * 255.0)), 255};
    }
    for (size_t p = 7; p < exact.size(); p += 97) s.shown.pixels[p].g = uint8_t(s.shown.pixels[p].g ^ 0x40);
    s.raw.pixels[exact.size() / 2].r = std::numeric_limits<float>::quiet_NaN();
    return s;
}

void expect_same(const CompareMetrics& a, const CompareMetrics& b) {
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_EQ(a.judged, b.judged);
    EXPECT_EQ(a.failing, b.failing);
    EXPECT_EQ(a.full_failing, b.full_failing);
    EXPECT_EQ(a.nan_inf, b.nan_inf);
    EXPECT_EQ(a.full, b.full);
    EXPECT_EQ(a.partial, b.partial);
    EXPECT_EQ(a.none, b.none);
    EXPECT_EQ(a.undefined, b.undefined);
    EXPECT_EQ(a.rmse, b.rmse);  // bit for bit: the same pixels in the same order
    EXPECT_EQ(a.max_error, b.max_error);
    EXPECT_EQ(a.failing_fraction, b.failing_fraction);
}

TEST(CompactSample, EveryMistakeScreensAsOnTheFullImage) {
    for (Task task : {Task::phong, Task::gouraud, Task::flat}) {
        SCOPED_TRACE(std::string(task_info(task).name));
        const Scene scene = test::lit_sphere(task, 24, 12, 64, 48, {0.3, 0.4, 3.0});
        const auto raster = rasterise_scene(scene, 1.0 / 16.0);
        const std::vector<Formulation> mistakes = mistake_catalogue(task);
        ASSERT_FALSE(mistakes.empty());
        const StudentImage student = student_from(shade_reference(scene, raster, mistakes[0]));
        // Every third pixel, and a run of consecutive ones: full, partial and empty pixels.
        std::vector<uint32_t> pixels, every_ninth;
        for (uint32_t p = 0; p < uint32_t(64 * 48); ++p)
            if (p % 3 == 0 || (p > 1500 && p < 1600)) pixels.push_back(p);
        for (size_t i = 0; i < pixels.size(); i += 3) every_ninth.push_back(pixels[i]);
        const CompactSample compact = compact_sample(*raster, student, pixels);
        ASSERT_EQ(compact.raster->width, int(pixels.size()));
        const std::vector<uint32_t> positions = compact_positions(pixels, every_ninth);
        ASSERT_EQ(positions.size(), every_ninth.size());
        for (size_t i = 0; i < positions.size(); ++i) EXPECT_EQ(pixels[positions[i]], every_ninth[i]);

        const std::vector<ReferenceImage> full = shade_references(scene, raster, mistakes);
        const std::vector<ReferenceImage> small = shade_references(scene, compact.raster, mistakes);
        for (size_t m = 0; m < mistakes.size(); ++m) {
            SCOPED_TRACE(mistakes[m].name);
            // Each compact candidate's colour is its full candidate's, bit for bit.
            for (size_t c = 0; c < compact.full_candidate.size(); ++c) {
                const glm::dvec3 a = small[m].candidate_colour[c], b = full[m].candidate_colour[compact.full_candidate[c]];
                for (int ch = 0; ch < 3; ++ch) {
                    if (!(std::isnan(a[ch]) && std::isnan(b[ch]))) {
                        ASSERT_EQ(a[ch], b[ch]);
                    }
                }
            }
            ReferenceImage here = small[m];
            here.candidate_undefined = compact.gather(full[m].candidate_undefined);
            for (NanOutput nan : {NanOutput::fails, NanOutput::matches_nan}) {
                expect_same(compare_images(compact.student, here, Tolerance{}, nullptr, nan, &compact.all).metrics,
                            compare_images(student, full[m], Tolerance{}, nullptr, nan, &pixels).metrics);
                expect_same(compare_images(compact.student, here, Tolerance{}, nullptr, nan, &positions).metrics,
                            compare_images(student, full[m], Tolerance{}, nullptr, nan, &every_ninth).metrics);
            }
        }
    }
}

TEST(CompactSample, AnEmptySampleHasNoPixels) {
    const Scene scene = test::lit_sphere(Task::phong, 8, 4, 16, 16, {0.0, 0.0, 3.0});
    const auto raster = rasterise_scene(scene, 1.0 / 16.0);
    const StudentImage student = student_from(shade_reference(scene, raster, Formulation{}));
    const CompactSample compact = compact_sample(*raster, student, {});
    EXPECT_EQ(compact.raster->candidates.size(), 0u);
    EXPECT_EQ(compact.raster->first.size(), 1u);
    EXPECT_EQ(compare_images(compact.student, shade_reference(scene, compact.raster, Formulation{}), Tolerance{},
                             nullptr, NanOutput::fails, &compact.all).metrics.judged, 0u);
}

TEST(CompactSample, PositionsRefuseAPixelOutsideTheSample) {
    EXPECT_THROW(compact_positions({1, 5, 9}, {5, 7}), std::logic_error);
    EXPECT_THROW(compact_positions({1, 5, 9}, {9, 5}), std::logic_error);  // out of order
    EXPECT_EQ(compact_positions({1, 5, 9}, {1, 9}), (std::vector<uint32_t>{0, 2}));
}

}  // namespace
}  // namespace glint
