#include "report/gradescope_report.hpp"

#include <gtest/gtest.h>

#include "report/student_answer.hpp"
#include "report_fixtures.hpp"

namespace glint {
namespace {

TEST(GradescopeReport, OneTestPerApplicableCaseWorthOnePoint) {
    const auto r = test::checked_report();
    const auto j = nlohmann::json::parse(gradescope_text(r));
    ASSERT_TRUE(j["tests"].is_array());
    ASSERT_EQ(j["tests"].size(), r.cases.size() - 1);  // the not-applicable case is left out
    for (const auto& t : j["tests"]) {
        EXPECT_TRUE(t["name"].is_string());
        EXPECT_EQ(t["max_score"], 1);
        EXPECT_TRUE(t["output"].is_string());
        const std::string status = t["status"];
        EXPECT_TRUE(status == "passed" || status == "failed") << status;
        EXPECT_EQ(t["score"], status == "passed" ? 1 : 0);
        EXPECT_NE(t["name"], "phong/torus-directional");
    }
    EXPECT_EQ(j["tests"][0]["name"], "phong/sphere-fine");
    EXPECT_EQ(j["tests"][0]["status"], "passed");
    EXPECT_EQ(j["tests"][1]["name"], "phong/light-behind");
    EXPECT_EQ(j["tests"][1]["status"], "failed");
    const std::string out = j["tests"][1]["output"];
    EXPECT_NE(out.find("**FAIL: 3021 px off (18.4%), up to 97 LSB**"), std::string::npos) << out;
    EXPECT_NE(out.find("max 97.00"), std::string::npos) << out;  // the figures stay, in the details block
    EXPECT_EQ(j["tests"][2]["name"], "phong/teapot");
    EXPECT_NE(j["tests"][2]["output"].get<std::string>().find("timed out"), std::string::npos);
}

// What a student reads on Gradescope agrees with the answer (issue 19): the
// top-level output holds the answer's lines; a case names no cause, neither
// "explained by" nor a parameter fit nor a closest formulation.
TEST(GradescopeReport, SaysTheAnswerOnceAndNoCausePerCase) {
    RunReport r = test::checked_report();
    r.diagnosis->advice = "point the light vector from the surface to the light";
    r.cases[1].explaining.push_back({"no-diffuse", "the diffuse term is missing", 0.9, 0.0, "", {}});
    r.cases[1].variant = "specular x objectColor";
    r.cases[1].fit = ParameterFit{};  // a fit on a structural diagnosis: a detail, never the student's
    r.cases[1].fit->explains = true;
    const auto j = nlohmann::json::parse(gradescope_text(r));
    const std::string top = j["output"];
    const StudentAnswer answer = student_answer(r);
    for (const auto& line : answer.lines()) {
        if (line != answer.verdict) {
            EXPECT_NE(top.find(markdown_text(line)), std::string::npos) << line << "\n" << top;
        }
    }
    EXPECT_NE(top.find("change: point the light vector"), std::string::npos) << top;
    const std::string failed = j["tests"][1]["output"];
    EXPECT_EQ(failed.find("explained by"), std::string::npos) << failed;
    EXPECT_EQ(failed.find("diffuse term is missing"), std::string::npos) << failed;
    EXPECT_EQ(failed.find("light vector reversed"), std::string::npos) << failed;
    EXPECT_EQ(failed.find("closest accepted"), std::string::npos) << failed;
    EXPECT_EQ(failed.find("parameter fit"), std::string::npos) << failed;
}

TEST(GradescopeReport, TopLevelScoreTimeAndVerdict) {
    const auto j = nlohmann::json::parse(gradescope_text(test::checked_report()));
    EXPECT_EQ(j["score"], 1);
    EXPECT_DOUBLE_EQ(j["execution_time"].get<double>(), 1.234);
    const std::string out = j["output"];
    EXPECT_NE(out.find("FAIL"), std::string::npos) << out;
    EXPECT_NE(out.find("1 of 5 cases passed"), std::string::npos) << out;
    EXPECT_NE(out.find("diagnosis: light vector reversed"), std::string::npos) << out;
}

TEST(GradescopeReport, UntrustedTextStaysValidJson) {
    const std::string text = gradescope_text(test::checked_report());
    const auto j = nlohmann::json::parse(text);  // would throw on invalid UTF-8
    const std::string out = j["tests"][1]["output"];
    EXPECT_NE(out.find("<script>alert(\"x\")</script> & 'q'"), std::string::npos) << out;
    EXPECT_EQ(out.find('\x01'), std::string::npos);
    EXPECT_EQ(out.find('\xff'), std::string::npos);
}

TEST(GradescopeReport, RejectedShaderScoresNothingAndShowsTheDiagnostics) {
    const auto j = nlohmann::json::parse(gradescope_text(test::rejected_report()));
    EXPECT_EQ(j["score"], 0);
    ASSERT_EQ(j["tests"].size(), 1u);
    EXPECT_EQ(j["tests"][0]["name"], "shaders");
    EXPECT_EQ(j["tests"][0]["status"], "failed");
    EXPECT_EQ(j["tests"][0]["max_score"], 0);
    const std::string out = j["output"];
    EXPECT_NE(out.find("SHADER REJECTED"), std::string::npos) << out;
    EXPECT_NE(out.find("shader.frag:22: error:"), std::string::npos) << out;
    EXPECT_NE(out.find("fragColor = vec4(<oops>"), std::string::npos) << out;
}

}  // namespace
}  // namespace glint
