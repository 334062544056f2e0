#include "report/junit_report.hpp"

#include <gtest/gtest.h>

#include "report/student_answer.hpp"
#include "report_fixtures.hpp"
#include "xml_check.hpp"

namespace glint {
namespace {

using test::XmlElement;

using test::named;

// The <testcase> with this name and the elements nested right inside it.
std::vector<std::string> children_of_case(const test::XmlParse& p, const std::string& case_name) {
    std::vector<std::string> out;
    bool inside = false;
    for (const auto& e : p.elements) {
        if (e.name == "testcase") inside = e.attrs.at("name") == case_name;
        else if (inside && e.parent == "testcase") out.push_back(e.name);
    }
    return out;
}

TEST(JunitReport, IsWellFormedWithOneSuiteAndOneTestcasePerCase) {
    const auto r = test::checked_report();
    const std::string xml = to_junit_xml(r);
    const auto p = test::parse_xml(xml);
    ASSERT_TRUE(p.ok) << p.error << "\n" << xml;
    EXPECT_EQ(p.elements.front().name, "testsuites");
    const auto suites = named(p, "testsuite");
    ASSERT_EQ(suites.size(), 1u);
    EXPECT_EQ(suites[0].attrs.at("name"), "glint check --task phong");
    EXPECT_EQ(suites[0].attrs.at("tests"), "6");
    EXPECT_EQ(suites[0].attrs.at("failures"), "2");  // failed, timed out
    EXPECT_EQ(suites[0].attrs.at("errors"), "1");
    EXPECT_EQ(suites[0].attrs.at("skipped"), "2");   // not applicable, not run
    EXPECT_EQ(suites[0].attrs.at("time"), "1.234");
    const auto cases = named(p, "testcase");
    ASSERT_EQ(cases.size(), r.cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
        EXPECT_EQ(cases[i].attrs.at("classname"), "phong");
        EXPECT_EQ(cases[i].attrs.at("name"), r.cases[i].name);
        EXPECT_EQ(cases[i].parent, "testsuite");
    }
    EXPECT_EQ(cases[1].attrs.at("time"), "0.081");  // 6 + 21 + 3.5 + 50.5 ms
}

TEST(JunitReport, FailureSkippedAndErrorFollowTheVerdict) {
    const auto p = test::parse_xml(to_junit_xml(test::checked_report()));
    ASSERT_TRUE(p.ok) << p.error;
    EXPECT_TRUE(children_of_case(p, "phong/sphere-fine").empty());
    EXPECT_EQ(children_of_case(p, "phong/light-behind"), std::vector<std::string>{"failure"});
    EXPECT_EQ(children_of_case(p, "phong/teapot"), std::vector<std::string>{"failure"});
    EXPECT_EQ(children_of_case(p, "phong/torus-directional"), std::vector<std::string>{"skipped"});
    EXPECT_EQ(children_of_case(p, "phong/plane-highlight"), std::vector<std::string>{"skipped"});
    EXPECT_EQ(children_of_case(p, "phong/cube-offaxis-close"), std::vector<std::string>{"error"});

    const auto failures = named(p, "failure");
    ASSERT_EQ(failures.size(), 2u);
    // The reason, the metrics and the diagnosis of the failed case.
    const auto& f = failures[0];
    EXPECT_EQ(f.attrs.at("type"), "FAIL");
    // The headline is the student answer's line for the case, nothing more (issue 19).
    EXPECT_EQ(f.attrs.at("message"), "FAIL: 3021 px off (18.4%), up to 97 LSB");
    EXPECT_NE(f.text.find("failing pixels: 3021 of 16384"), std::string::npos) << f.text;
    EXPECT_NE(f.text.find("pixel (10, 20) full"), std::string::npos) << f.text;
    EXPECT_EQ(failures[1].attrs.at("type"), "TIMEOUT");
    EXPECT_NE(failures[1].attrs.at("message").find("timed out after 10.0 s"), std::string::npos);

    const auto props = named(p, "property");
    bool verdict = false, diagnosis = false;
    for (const auto& e : props) {
        if (e.attrs.at("name") == "verdict") verdict = e.attrs.at("value") == "FAIL";
        if (e.attrs.at("name") == "diagnosis") diagnosis = e.attrs.at("value").find("light vector reversed") != std::string::npos;
    }
    EXPECT_TRUE(verdict);
    EXPECT_TRUE(diagnosis);
}

// A case's headline names no cause: not the run's diagnosis again, and not a
// mistake the diagnosis did not name (the old headline listed "explained by: ..."
// for every mistake that matched the case, symptoms included).
TEST(JunitReport, HeadlinesSayWhatTheAnswerSaysAndNoCause) {
    RunReport r = test::checked_report();
    r.cases[1].explaining.push_back({"no-diffuse", "the diffuse term is missing", 0.9, 0.0, "", {}});
    r.cases[1].variant = "specular x objectColor";  // a closest formulation that is not the reference
    const auto p = test::parse_xml(to_junit_xml(r));
    ASSERT_TRUE(p.ok) << p.error;
    const auto failures = named(p, "failure");
    ASSERT_EQ(failures.size(), 2u);
    const std::string message = failures[0].attrs.at("message");
    EXPECT_EQ(message.find("explained by"), std::string::npos) << message;
    EXPECT_EQ(message.find("diffuse term is missing"), std::string::npos) << message;
    EXPECT_EQ(message.find("light vector reversed"), std::string::npos) << message;
    EXPECT_EQ(message.find("closest accepted"), std::string::npos) << message;
    EXPECT_EQ(message, case_answer(r.cases[1]));
    EXPECT_EQ(failures[1].attrs.at("message"), case_answer(r.cases[3]));  // the timed-out case: its reason
}

TEST(JunitReport, EscapesUntrustedText) {
    const std::string xml = to_junit_xml(test::checked_report());
    EXPECT_EQ(xml.find("<script>"), std::string::npos);
    EXPECT_NE(xml.find("&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &#39;q&#39;"), std::string::npos);
    EXPECT_EQ(xml.find('\x01'), std::string::npos);
    EXPECT_EQ(xml.find('\xff'), std::string::npos);
    const auto p = test::parse_xml(xml);
    ASSERT_TRUE(p.ok) << p.error;
    const auto failures = named(p, "failure");
    // Decoded, the text is what the student wrote (bar the bytes XML cannot carry).
    EXPECT_NE(failures[0].text.find("<script>alert(\"x\")</script> & 'q'"), std::string::npos) << failures[0].text;
}

TEST(JunitReport, RejectedShaderIsOneFailingTestcaseWithTheDiagnostics) {
    const auto p = test::parse_xml(to_junit_xml(test::rejected_report()));
    ASSERT_TRUE(p.ok) << p.error;
    const auto cases = named(p, "testcase");
    ASSERT_EQ(cases.size(), 1u);
    EXPECT_EQ(cases[0].attrs.at("name"), "shaders");
    EXPECT_EQ(cases[0].attrs.at("classname"), "lambert");
    const auto failures = named(p, "failure");
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_EQ(failures[0].attrs.at("type"), "rejected");
    EXPECT_NE(failures[0].attrs.at("message").find("shader.frag:22: '<script>"), std::string::npos)
        << failures[0].attrs.at("message");
    EXPECT_NE(failures[0].text.find("fragColor = vec4(<oops> && \"x\");"), std::string::npos) << failures[0].text;
    EXPECT_EQ(named(p, "testsuite")[0].attrs.at("failures"), "1");
}

}  // namespace
}  // namespace glint
