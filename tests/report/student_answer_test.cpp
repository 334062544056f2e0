// report/student_answer.hpp and text_report's two modes on hand-made reports
// (issue 19): the answer says what is wrong, what to change and where, in
// words; without a named mistake it says so, with the candidates in words;
// the default text leaves the detail (and every internal name) to --verbose.
#include "report/student_answer.hpp"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "report/outcome_text.hpp"
#include "report/text_report.hpp"
#include "report_fixtures.hpp"

namespace glint {
namespace {

std::string text_of(const RunReport& r, bool verbose) {
    std::ostringstream out;
    write_text_report(out, r, false, verbose);
    return out.str();
}

TEST(StudentAnswer, SaysWhatIsWrongWhatToChangeAndWhere) {
    RunReport r = test::checked_report();
    r.diagnosis->advice = "point the light vector from the surface to the light";
    const StudentAnswer a = student_answer(r);
    EXPECT_EQ(a.diagnosis, "diagnosis: light vector reversed");
    EXPECT_EQ(a.change, "change: point the light vector from the surface to the light");
    EXPECT_EQ(a.seen_in, "seen in: 1 of the 1 failing cases: phong/light-behind");
    const std::vector<std::string> lines = a.lines();
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].rfind("verdict: FAIL", 0), 0u) << lines[0];
    EXPECT_EQ(lines[1], a.diagnosis);
    EXPECT_EQ(lines[2], a.change);
}

TEST(StudentAnswer, MistakesGivingTheSameImageAreOneSentenceWithOr) {
    RunReport r = test::checked_report();
    r.diagnosis->name.clear();
    r.diagnosis->also_possible = {"light-reversed", "view-reversed"};
    r.diagnosis->advice.clear();
    const StudentAnswer a = student_answer(r);
    // One sentence with "or" (issue 19): the catalogue's words where a case has
    // them, the name made readable where none does; neither alone.
    EXPECT_EQ(a.diagnosis, "diagnosis: light vector reversed, or view reversed (these give the same image; glint "
                           "cannot tell which)");
    EXPECT_TRUE(a.change.empty());
    const std::vector<std::string> lines = a.lines();
    EXPECT_EQ(std::count_if(lines.begin(), lines.end(),
                            [](const std::string& l) { return l.find("reversed") != std::string::npos; }),
              1);
    r.diagnosis->advice = "point the light vector at the light, or point the view vector at the camera";
    EXPECT_EQ(student_answer(r).change,
              "change: point the light vector at the light, or point the view vector at the camera");
    r.diagnosis.reset();
    EXPECT_EQ(student_answer(r).diagnosis, "diagnosis: none; no known mistake explains the failing images clearly");
}

TEST(StudentAnswer, TheDefaultTextLeavesDetailAndInternalNamesToVerbose) {
    RunReport r = test::checked_report();
    r.cases[1].notes = {"raw fragColor: 72 px with a channel above 1 (the canvas clamps it to 0..1)"};
    const std::string plain = text_of(r, false), verbose = text_of(r, true);
    EXPECT_EQ(plain.find("light-reversed"), std::string::npos) << plain;
    EXPECT_EQ(plain.find("stability:"), std::string::npos) << plain;
    EXPECT_EQ(plain.find("above 1"), std::string::npos) << plain;
    EXPECT_EQ(plain.find("closest accepted"), std::string::npos) << plain;
    EXPECT_NE(plain.find("diagnosis: light vector reversed"), std::string::npos) << plain;
    EXPECT_NE(plain.find("phong/light-behind"), std::string::npos) << plain;
    // --verbose keeps it all: the figures, the note, the internal name beside the figures.
    EXPECT_NE(verbose.find("stability:"), std::string::npos) << verbose;
    EXPECT_NE(verbose.find("note: raw fragColor: 72 px"), std::string::npos) << verbose;
    EXPECT_NE(verbose.find("diagnosis figures: light-reversed"), std::string::npos) << verbose;
    // The closest accepted formulation is the reference itself here: it tells nothing, even in --verbose.
    EXPECT_EQ(verbose.find("closest accepted formulation: reference"), std::string::npos) << verbose;
}

TEST(StudentAnswer, ThePassingTextIsShort) {
    RunReport r = test::checked_report();
    r.cases = {r.cases[0]};  // the passing case
    r.diagnosis.reset();
    r.shaders[0].warnings.clear();
    const std::string plain = text_of(r, false);
    EXPECT_EQ(std::count(plain.begin(), plain.end(), '\n'), 2) << plain;
    EXPECT_NE(plain.find("verdict: PASS (1 passed)"), std::string::npos) << plain;
}

}  // namespace
}  // namespace glint
