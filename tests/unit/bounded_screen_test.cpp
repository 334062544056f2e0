// diagnose/bounded_screen.hpp: screening the catalogue chunk by chunk must
// name exactly the mistakes the plain screen (every mistake compared on the
// whole sample, then ScreenBars::passed_by) gives a full look: a mistake it
// rules out is never looked at again, so one wrongly ruled out could move a
// diagnosis. And it must rule out most of a far-off catalogue, or it saves nothing.
#include "diagnose/bounded_screen.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "compare/image_compare.hpp"
#include "diagnose/compact_sample.hpp"
#include "reference/formulation.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/task.hpp"
#include "test_support.hpp"

namespace glint {
namespace {

// One formulation's image as a student would show it, with every 89th pixel's green off.
StudentImage student_from(const ReferenceImage& ref) {
    const DoubleImage exact = exact_image(ref);
    StudentImage s{FloatImage(exact.width, exact.height), Rgba8Image(exact.width, exact.height)};
    for (size_t p = 0; p < exact.size(); ++p) {
        const glm::dvec4 c = glm::clamp(exact.pixels[p], 0.0, 1.0);
        s.raw.pixels[p] = glm::vec4(c);
        s.shown.pixels[p] = Rgba8{uint8_t(std::lround(c.r * 255.0)), uint8_t(std::lround(c.g * 255.0)),
                                  uint8_t(std::lround(c.b * 255.0)), 255};
    }
    for (size_t p = 5; p < exact.size(); p += 89) s.shown.pixels[p].g = uint8_t(s.shown.pixels[p].g ^ 0x20);
    return s;
}

struct Counts {
    size_t ruled_out = 0, worth = 0, undecided = 0, per_vertex = 0;
};

// Each mistake's bounded verdict against the plain screen's, for a student who
// reversed the light vector: a mistake the bounded screen decides, it decides
// as the plain one does.
Counts screen_both_ways(Task task, std::optional<ScreenBars> given = std::nullopt) {
    const Scene scene = test::lit_sphere(task, 24, 12, 64, 48, {0.3, 0.4, 3.0});
    const auto raster = rasterise_scene(scene, 1.0 / 16.0);
    const std::vector<Formulation> mistakes = mistake_catalogue(task);
    const auto wrote =
        std::find_if(mistakes.begin(), mistakes.end(), [](const Formulation& f) { return f.name == "light-reversed"; });
    if (wrote == mistakes.end()) {
        ADD_FAILURE() << "no light-reversed mistake";
        return {};
    }
    const StudentImage student = student_from(shade_reference(scene, raster, *wrote));
    const ReferenceImage reference = shade_reference(scene, raster, Formulation{});
    const CompareResult against = compare_images(student, reference, Tolerance{});
    std::vector<uint32_t> pixels, failing;
    for (uint32_t p = 0; p < uint32_t(64 * 48); ++p) {
        const bool fails = !(against.error_map.pixels[p] <= Tolerance{}.lsb);
        if (p % 3 == 0 || fails) pixels.push_back(p);
        if (fails) failing.push_back(p);
    }
    const ScreenBars bars =
        given ? *given
              : ScreenBars::half_of(
                    compare_images(student, reference, Tolerance{}, nullptr, NanOutput::fails, &pixels).metrics);
    VertexCache<double> cache;
    const ScreenContext context{scene, *raster, student, Tolerance{}, nullptr, reference.candidate_undefined, cache};
    const std::vector<ScreenVerdict> verdicts = bounded_screen(context, mistakes, pixels, failing, bars);
    EXPECT_EQ(verdicts.size(), mistakes.size());

    const CompactSample compact = compact_sample(*raster, student, pixels);
    const std::vector<uint8_t> undefined = compact.gather(reference.candidate_undefined);
    const std::vector<ReferenceImage> plain = shade_references(scene, compact.raster, mistakes);
    Counts counts;
    for (size_t m = 0; m < mistakes.size(); ++m) {
        SCOPED_TRACE(mistakes[m].name);
        ReferenceImage here = plain[m];
        take_reference_undefined(here, undefined);
        const bool passed = bars.passed_by(
            compare_images(compact.student, here, Tolerance{}, nullptr, NanOutput::matches_nan, &compact.all).metrics);
        if (mistakes[m].stage_for(task) == EvaluationStage::per_vertex) {
            // Each chunk would evaluate every vertex again: left to the plain screen.
            EXPECT_EQ(verdicts[m], ScreenVerdict::undecided);
            ++counts.per_vertex;
        }
        switch (verdicts[m]) {
            case ScreenVerdict::ruled_out:
                EXPECT_FALSE(passed);
                ++counts.ruled_out;
                break;
            case ScreenVerdict::worth_a_full_look:
                EXPECT_TRUE(passed);
                ++counts.worth;
                break;
            case ScreenVerdict::undecided: ++counts.undecided; break;
        }
    }
    return counts;
}

TEST(BoundedScreen, RulesOutOnlyWhatThePlainScreenRulesOut) {
    for (Task task : {Task::phong, Task::blinn_phong, Task::flat}) {
        SCOPED_TRACE(std::string(task_info(task).name));
        const Counts c = screen_both_ways(task);
        EXPECT_GE(c.worth, 1u);                         // the mistake the student wrote, at least
        EXPECT_GT(c.ruled_out, c.worth + c.undecided);  // a far-off catalogue is mostly ruled out
    }
}

// Passing either bar is enough: with every failing fraction under its bar,
// no mistake may be ruled out however far off its RMSE is, and the other way round.
TEST(BoundedScreen, NeverRulesOutAMistakeUnderOneBar) {
    for (const ScreenBars bars : {ScreenBars{1.0, 0.0}, ScreenBars{0.0, 1e9}}) {
        const Counts c = screen_both_ways(Task::phong, bars);
        EXPECT_EQ(c.ruled_out, 0u);
        EXPECT_GT(c.worth, 0u);
    }
}

TEST(BoundedScreen, LeavesAPerVertexTaskToThePlainScreen) {
    const Counts c = screen_both_ways(Task::gouraud);
    EXPECT_GT(c.per_vertex, 0u);
    EXPECT_GE(c.undecided, c.per_vertex);
}

}  // namespace
}  // namespace glint
