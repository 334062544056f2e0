// "cannot check" (an unbound sampler, exit 5) and the 16-bit note read the
// same in every report: text, JSON, JUnit, Gradescope.
#include <sstream>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "report/gradescope_report.hpp"
#include "outcome/outcome_json.hpp"
#include "report/junit_report.hpp"
#include "report/outcome_text.hpp"
#include "report/text_report.hpp"
#include "report_fixtures.hpp"
#include "xml_check.hpp"

namespace glint {
namespace {

using test::named;

TEST(CannotCheck, EveryReportSaysSoWithExitFive) {
    const RunReport r = test::cannot_check_report();
    EXPECT_EQ(r.exit_code(), ExitCode::cannot_check);
    EXPECT_EQ(run_verdict_word(r), "CANNOT CHECK");
    EXPECT_FALSE(r.ran_cases());

    std::ostringstream text;
    write_text_report(text, r, false);
    EXPECT_NE(text.str().find("cannot check: the shader samples texture diffuseMap"), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("verdict: CANNOT CHECK"), std::string::npos) << text.str();

    const auto j = to_json(r);
    EXPECT_EQ(j["summary"]["exit_code"], 5);
    EXPECT_EQ(j["summary"]["verdict"], "CANNOT CHECK");
    EXPECT_NE(j["cannot_check"].get<std::string>().find("--bind diffuseMap=1,1,1"), std::string::npos);
    EXPECT_EQ(shader_from_json(shader_to_json(r.shaders[0])).cannot_check, r.shaders[0].cannot_check);

    const auto x = test::parse_xml(to_junit_xml(r));
    ASSERT_TRUE(x.ok) << x.error;
    const auto errors = named(x, "error");
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].attrs.at("type"), "cannot-check");
    EXPECT_EQ(named(x, "testsuite")[0].attrs.at("errors"), "1");
    EXPECT_EQ(named(x, "testsuite")[0].attrs.at("failures"), "0");

    const auto g = nlohmann::json::parse(gradescope_text(r));
    EXPECT_EQ(g["score"], 0);
    ASSERT_EQ(g["tests"].size(), 1u);
    EXPECT_EQ(g["tests"][0]["name"], "shaders");
    EXPECT_NE(g["output"].get<std::string>().find("CANNOT CHECK"), std::string::npos);
}

TEST(SixteenBitNote, SumsTheCasesAndNeverChangesTheVerdict) {
    RunReport r = test::checked_report();
    const ExitCode code = r.exit_code();
    EXPECT_EQ(sixteen_bit_text(r), "");
    r.shaders[0].asks_reduced_precision = true;
    for (auto& c : r.cases) c.at_16_bits = SixteenBitRun{true, 0.5, 0};
    r.cases[0].at_16_bits = SixteenBitRun{false, 37.2, 120};
    EXPECT_EQ(r.exit_code(), code);
    const std::string note = sixteen_bit_text(r);
    EXPECT_EQ(note, fmt::format("at 16 bits (mediump as phones run it): 1 of {} cases would fail, worst 37 LSB in {}",
                                r.cases.size(), r.cases[0].name));
    EXPECT_EQ(to_json(r)["at_16_bits"]["would_fail"], 1);
    EXPECT_EQ(case_from_json(case_to_json(r.cases[0])).at_16_bits->failing, 120u);
    std::ostringstream text;
    write_text_report(text, r, false);
    EXPECT_NE(text.str().find(note), std::string::npos);
}

}  // namespace
}  // namespace glint
