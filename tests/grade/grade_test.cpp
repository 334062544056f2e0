#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "grade/grade_result.hpp"
#include "grade/grade_runner.hpp"
#include "check/submission.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Submissions : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("glint-grade-test-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_);
    }
    void TearDown() override { fs::remove_all(root_); }
    fs::path folder(const std::string& name, std::initializer_list<const char*> files) {
        const fs::path dir = root_ / name;
        fs::create_directories(dir);
        for (const char* f : files) std::ofstream(dir / f) << "x";
        return dir;
    }
    fs::path root_;
};

TEST_F(Submissions, AShaderPairWithAnyNames) {
    const auto s = inspect_submission(folder("alice", {"my vertex.vert", "Lighting.FRAG", "notes.txt"}));
    EXPECT_EQ(s.kind, Submission::Kind::shader_pair);
    EXPECT_EQ(s.name, "alice");
    EXPECT_EQ(s.vertex, "my vertex.vert");
    EXPECT_EQ(s.fragment, "Lighting.FRAG");
}

TEST_F(Submissions, ExportsAreProjects) {
    const auto json_export = inspect_submission(folder("bob", {"shaderlab.json"}));
    EXPECT_EQ(json_export.kind, Submission::Kind::project);
    EXPECT_EQ(json_export.project, "shaderlab.json");
    const auto zip = inspect_submission(folder("carol", {"lab3.zip"}));
    EXPECT_EQ(zip.kind, Submission::Kind::project);
    EXPECT_EQ(zip.project, "lab3.zip");
    // a complete pair wins over an export beside it; an incomplete one does not
    EXPECT_EQ(inspect_submission(folder("dave", {"a.vert", "a.frag", "shaderlab.json"})).kind,
              Submission::Kind::shader_pair);
    EXPECT_EQ(inspect_submission(folder("erin", {"a.vert", "shaderlab.json"})).kind, Submission::Kind::project);
}

TEST_F(Submissions, WhatCannotBeRunSaysWhy) {
    const auto empty = inspect_submission(folder("empty", {"README.md"}));
    EXPECT_EQ(empty.kind, Submission::Kind::invalid);
    EXPECT_NE(empty.problem.find("no shaders"), std::string::npos);
    const auto two = inspect_submission(folder("two", {"a.vert", "b.vert", "c.frag"}));
    EXPECT_EQ(two.kind, Submission::Kind::invalid);
    EXPECT_NE(two.problem.find("2 *.vert (a.vert, b.vert)"), std::string::npos) << two.problem;
    const auto frag_only = inspect_submission(folder("frag-only", {"c.frag"}));
    EXPECT_NE(frag_only.problem.find("no *.vert beside c.frag"), std::string::npos) << frag_only.problem;
    const auto zips = inspect_submission(folder("zips", {"a.zip", "b.zip"}));
    EXPECT_EQ(zips.kind, Submission::Kind::invalid);
    EXPECT_NE(zips.problem.find("several"), std::string::npos);
}

TEST_F(Submissions, FoldersSortedHiddenAndLooseFilesSkipped) {
    folder("zed", {"a.vert", "a.frag"});
    folder("amy", {});
    folder(".git", {"a.vert", "a.frag"});
    std::ofstream(root_ / "loose.vert") << "x";
    const auto all = find_submissions(root_);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].name, "amy");
    EXPECT_EQ(all[1].name, "zed");
}

Submission pair_submission(const std::string& name = "alice") {
    Submission s;
    s.name = name;
    s.kind = Submission::Kind::shader_pair;
    s.vertex = "shader.vert";
    s.fragment = "shader.frag";
    return s;
}

CheckExit exited(int code) {
    CheckExit e;
    e.code = code;
    return e;
}

json report_with(std::initializer_list<std::pair<const char*, const char*>> cases, json diagnosis = nullptr) {
    json j{{"cases", json::array()}, {"diagnosis", diagnosis}, {"shaders", json::array()}};
    for (const auto& [name, verdict] : cases) j["cases"].push_back({{"name", name}, {"verdict", verdict}, {"reason", ""}});
    return j;
}

TEST(ClassifyCheck, PassCountsApplicableCases) {
    const auto r = classify_check(pair_submission(), exited(0),
                                  report_with({{"a", "pass"}, {"b", "pass"}, {"c", "n/a"}}), "");
    EXPECT_EQ(r.verdict, GradeVerdict::pass);
    EXPECT_EQ(r.cases_passed, 2u);
    EXPECT_EQ(r.cases_total, 2u);
    EXPECT_DOUBLE_EQ(r.score, 1.0);
    EXPECT_EQ(r.diagnosis, "");
}

TEST(ClassifyCheck, FailCarriesTheDiagnosis) {
    const json d{{"mistake", "light-reversed"}, {"description", "light vector reversed"}, {"also_possible", json::array()}};
    auto r = classify_check(pair_submission(), exited(1), report_with({{"a", "pass"}, {"b", "FAIL"}, {"c", "FAIL"}}, d), "");
    EXPECT_EQ(r.verdict, GradeVerdict::fail);
    EXPECT_EQ(r.cases_passed, 1u);
    EXPECT_EQ(r.cases_total, 3u);
    EXPECT_NEAR(r.score, 1.0 / 3.0, 1e-12);
    EXPECT_EQ(r.diagnosis, "light vector reversed");
    const json several{{"mistake", nullptr}, {"description", ""}, {"also_possible", {"x", "y"}}};
    r = classify_check(pair_submission(), exited(1), report_with({{"b", "FAIL"}}, several), "");
    EXPECT_EQ(r.diagnosis, "one of: x; y");
    r = classify_check(pair_submission(), exited(1), report_with({{"b", "FAIL"}}), "");
    EXPECT_EQ(r.diagnosis, "no known mistake explains the failing images");
}

TEST(ClassifyCheck, TimeoutsAndCrashesInsideTheCheck) {
    json j = report_with({{"a", "pass"}, {"b", "TIMEOUT"}, {"c", "not run"}});
    j["cases"][1]["reason"] = "timed out after 5.0 s";
    auto r = classify_check(pair_submission(), exited(1), j, "");
    EXPECT_EQ(r.verdict, GradeVerdict::timed_out);
    EXPECT_EQ(r.cases_passed, 1u);
    EXPECT_EQ(r.cases_total, 3u);
    EXPECT_EQ(r.diagnosis, "b: timed out after 5.0 s");
    j["cases"][1]["verdict"] = "CRASH";
    EXPECT_EQ(classify_check(pair_submission(), exited(1), j, "").verdict, GradeVerdict::crashed);
}

TEST(ClassifyCheck, RejectedNamesTheFirstError) {
    json j = report_with({});
    j["shaders"].push_back({{"rejected", true},
                            {"diagnostics", {{{"severity", "warning"}, {"file", "shader.frag"}, {"line", 3}, {"message", "w"}},
                                             {{"severity", "error"}, {"file", "shader.frag"}, {"line", 22}, {"message", "syntax error"}}}}});
    const auto r = classify_check(pair_submission(), exited(2), j, "");
    EXPECT_EQ(r.verdict, GradeVerdict::rejected);
    EXPECT_EQ(r.diagnosis, "shader.frag:22: syntax error");
    EXPECT_EQ(r.cases_total, 0u);
    EXPECT_DOUBLE_EQ(r.score, 0.0);
}

TEST(ClassifyCheck, CannotCheckIsItsOwnVerdict) {
    nlohmann::json j = report_with({});
    j["cannot_check"] = "cannot check: the shader samples texture diffuseMap, ... --bind diffuseMap=1,1,1";
    const auto r = classify_check(pair_submission(), exited(5), j, "");
    EXPECT_EQ(r.verdict, GradeVerdict::cannot_check);
    EXPECT_EQ(grade_verdict_name(r.verdict), "cannot-check");
    EXPECT_NE(r.diagnosis.find("--bind diffuseMap=1,1,1"), std::string::npos) << r.diagnosis;
    EXPECT_EQ(r.score, 0.0);
}

TEST(ClassifyCheck, InputErrorsQuoteGlint) {
    auto r = classify_check(pair_submission(), exited(3), std::nullopt,
                            "glint: active uniform vec3 tint has no binding; use --bind tint=SEMANTIC\n");
    EXPECT_EQ(r.verdict, GradeVerdict::input_error);
    EXPECT_EQ(r.diagnosis, "active uniform vec3 tint has no binding; use --bind tint=SEMANTIC");
    r = classify_check(pair_submission(), exited(3), std::nullopt,
                       "glint: cannot bind the shader's inputs:\n  active uniform mat3 n has no binding\nmore\n");
    EXPECT_EQ(r.diagnosis, "cannot bind the shader's inputs: active uniform mat3 n has no binding");
    Submission project = pair_submission();
    project.kind = Submission::Kind::project;
    project.project = "shaderlab.json";
    r = classify_check(project, exited(3), std::nullopt,
                       "The following argument was not expected: --project\nRun with --help for more information.\n");
    EXPECT_EQ(r.verdict, GradeVerdict::input_error);
    EXPECT_EQ(r.diagnosis, "ShaderLabWeb export shaderlab.json: The following argument was not expected: --project");
}

TEST(ClassifyCheck, TheCheckItselfDying) {
    CheckExit signalled;
    signalled.kind = CheckExit::Kind::signalled;
    signalled.signal = 11;
    auto r = classify_check(pair_submission(), signalled, std::nullopt, "");
    EXPECT_EQ(r.verdict, GradeVerdict::crashed);
    EXPECT_EQ(r.diagnosis, "glint check died (signal 11, SIGSEGV)");
    CheckExit watchdog;
    watchdog.kind = CheckExit::Kind::watchdog;
    watchdog.limit_s = 70;
    EXPECT_EQ(classify_check(pair_submission(), watchdog, std::nullopt, "").verdict, GradeVerdict::timed_out);
    r = classify_check(pair_submission(), exited(4), std::nullopt, "glint: internal error: boom\n");
    EXPECT_EQ(r.verdict, GradeVerdict::crashed);
    EXPECT_EQ(r.diagnosis, "glint check exited with code 4: internal error: boom");
}

TEST(SummaryCsv, HeaderRowsAndQuoting) {
    GradeResult a;
    a.submission = "o'brien, jr";
    a.verdict = GradeVerdict::fail;
    a.cases_passed = 5;
    a.cases_total = 7;
    a.score = 5.0 / 7.0;
    a.diagnosis = "normal \"not\" renormalised\nagain";
    GradeResult b;
    b.submission = "=HYPERLINK(\"x\")";
    b.verdict = GradeVerdict::input_error;
    b.diagnosis = "no shaders";
    EXPECT_EQ(summary_csv({a, b}),
              "submission,verdict,cases_passed,cases_total,score,diagnosis\n"
              "\"o'brien, jr\",fail,5,7,0.714,\"normal \"\"not\"\" renormalised again\"\n"
              "\"'=HYPERLINK(\"\"x\"\")\",input-error,0,0,0.000,no shaders\n");
    EXPECT_EQ(csv_field("-1"), "'-1");
    EXPECT_EQ(csv_field("plain"), "plain");
}

// grade --cross-check: a cross_check column only when asked, before the diagnosis.
TEST(SummaryCsv, CrossCheckColumnOnlyWhenAsked) {
    GradeResult a;
    a.submission = "ann";
    a.verdict = GradeVerdict::pass;
    a.cases_passed = a.cases_total = 2;
    a.score = 1.0;
    const std::string plain = summary_csv({a});
    EXPECT_EQ(plain.find("cross_check"), std::string::npos);
    a.cross_check = "1 of 2 implementation-dependent";
    EXPECT_EQ(summary_csv({a}),
              "submission,verdict,cases_passed,cases_total,score,cross_check,diagnosis\n"
              "ann,pass,2,2,1.000,1 of 2 implementation-dependent,\n");
}

// What the check's JSON says per case, counted; no cross-checked case is "not run", not "0 of 0".
TEST(CrossCheckOf, CountsFlaggedCasesAndSaysWhenNoneRan) {
    const auto report = nlohmann::json::parse(R"({"cases": [
        {"name": "a", "verdict": "pass", "cross_check": {"implementation_dependent": true}},
        {"name": "b", "verdict": "pass", "cross_check": {"implementation_dependent": false}},
        {"name": "c", "verdict": "n/a"}]})");
    EXPECT_EQ(cross_check_of(report), "1 of 2 implementation-dependent");
    EXPECT_EQ(cross_check_of(nlohmann::json::parse(R"({"cases": [{"name": "a", "verdict": "pass"}]})")), "not run");
    EXPECT_EQ(cross_check_of(nlohmann::json::parse(R"({"cases": 3})")), "not run");
}

TEST(CheckArguments, TheCheckFindsTheFilesItselfAndFlagsPassThrough) {
    GradeOptions o;
    o.task = "lambert";
    o.out_dir = "/tmp/out";
    o.timeout_s = 5;
    o.extra = {"--root", "/r"};
    Submission s = pair_submission("amy");
    s.vertex = "-x.vert";  // never an argument, so never taken for an option
    const auto a = check_arguments(s, o);
    const std::vector<std::string> want{"check", "--task", "lambert", "--submission", ".",
                                        "--json", "/tmp/out/amy/check.json", "--report", "/tmp/out/amy/report",
                                        "--images", "failing", "--timeout", "5", "--root", "/r"};
    EXPECT_EQ(a, want);
    // An export is found the same way (the same discovery, which follows no link).
    s.kind = Submission::Kind::project;
    s.project = "shaderlab.json";
    EXPECT_EQ(check_arguments(s, o), want);
}

}  // namespace
}  // namespace glint
