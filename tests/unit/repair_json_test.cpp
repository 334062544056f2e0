// The repair search's result crosses from the GL child to the parent as JSON
// (run/suite_runner.cpp): its cost by phase must arrive as the child measured
// it, or every report's repair_search.timings_ms would read zero.
#include <gtest/gtest.h>

#include "outcome/outcome_json.hpp"

namespace glint {
namespace {

TEST(RepairJson, TheCostByPhaseSurvivesTheTripFromTheChild) {
    RepairResult r;
    r.renders = 27;
    r.capped = true;
    r.stopped = "it ran for --fix-wall-cap's 1e-06 s of wall time";
    r.cost.prepare = {12.5, 6.25};
    r.cost.render = {30.0, 9.0};
    r.cost.sanitized = {4.0, 1.5};
    r.cost.judge = {50.0, 20.0};
    r.cost.glslang_ms = 3.0;
    r.cost.driver_ms = 2.0;
    r.cost.reused = 7;
    const RepairResult back = repair_from_json(repair_to_json(r, true));
    EXPECT_EQ(back.renders, 27u);
    EXPECT_TRUE(back.capped);
    EXPECT_EQ(back.stopped, r.stopped);
    EXPECT_DOUBLE_EQ(back.cost.prepare.wall_ms, 12.5);
    EXPECT_DOUBLE_EQ(back.cost.prepare.cpu_ms, 6.25);
    EXPECT_DOUBLE_EQ(back.cost.render.cpu_ms, 9.0);
    EXPECT_DOUBLE_EQ(back.cost.sanitized.wall_ms, 4.0);
    EXPECT_DOUBLE_EQ(back.cost.judge.cpu_ms, 20.0);
    EXPECT_DOUBLE_EQ(back.cost.glslang_ms, 3.0);
    EXPECT_DOUBLE_EQ(back.cost.driver_ms, 2.0);
    EXPECT_EQ(back.cost.reused, 7u);
}

TEST(RepairJson, AReportWithoutTheCostReadsAsNone) {
    // A report written before timings_ms existed (or by a child that sent none).
    nlohmann::json j = repair_to_json(RepairResult{}, false);
    j.erase("timings_ms");
    j["renders"] = 5;
    const RepairResult back = repair_from_json(j);
    EXPECT_EQ(back.renders, 5u);
    EXPECT_DOUBLE_EQ(back.cost.judge.wall_ms, 0.0);
    EXPECT_EQ(back.cost.reused, 0u);
    j["timings_ms"] = "not an object";
    EXPECT_DOUBLE_EQ(repair_from_json(j).cost.render.cpu_ms, 0.0);
}

}  // namespace
}  // namespace glint
