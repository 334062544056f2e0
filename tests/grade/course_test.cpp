// The course file (report/course_file.hpp): its grammar and errors, the
// score's fixed total over every submission shape, results.json against
// Gradescope's documented schema, the class index page and shard specs.
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "grade/shards.hpp"
#include "report/class_index.hpp"
#include "report/course_file.hpp"
#include "report/gradescope_report.hpp"
#include "report_fixtures.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

using nlohmann::json;
using Kind = CaseForScore::Kind;

std::string error_of(const std::string& text) {
    try {
        parse_course_text(text, "course.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(CourseFile, ReadsEveryKey) {
    const CourseFile c = parse_course_text(R"(points = 100
not_applicable = "passed"
[results]
visibility = "after_due_date"
stdout_visibility = "visible"
[task.phong]
points = 40
[weight]
"phong/stiff/*" = 0.5
"phong/stiff/mirrored" = 3
[visibility]
"*/teapot" = "hidden"
[count]
"phong/light-behind" = false
)",
                                           "course.toml");
    EXPECT_EQ(c.total("phong"), 40);
    EXPECT_EQ(c.total("lambert"), 100);
    EXPECT_EQ(c.not_applicable, CourseFile::NotApplicable::passed);
    EXPECT_EQ(c.visibility, "after_due_date");
    EXPECT_EQ(c.stdout_visibility, "visible");
    EXPECT_EQ(c.weight("phong/stiff/grazing-light"), 0.5);
    EXPECT_EQ(c.weight("phong/stiff/mirrored"), 3);  // written later: wins over phong/stiff/*
    EXPECT_EQ(c.weight("phong/sphere-fine"), 1);
    EXPECT_EQ(c.case_visibility("phong/teapot"), "hidden");
    EXPECT_EQ(c.case_visibility("phong/sphere-fine"), "visible");
    EXPECT_FALSE(c.counts_case("phong/light-behind"));
    EXPECT_TRUE(c.counts_case("phong/sphere-fine"));
    EXPECT_FALSE(c.counts_case("project/lab3"));  // only some submissions have one
}

TEST(CourseFile, TheLaterLineWinsWhateverTheKeysSortAs) {
    // toml++ keeps keys sorted: "a*" < "phong/*"; the file's order must decide.
    const CourseFile c = parse_course_text("points = 1\n[weight]\n\"phong/*\" = 2\n\"*\" = 5\n", "c.toml");
    EXPECT_EQ(c.weight("phong/x"), 5);
}

TEST(CourseFile, ErrorsNameTheFileAndLine) {
    EXPECT_EQ(error_of("points = 100\npoints = 3\n").rfind("course.toml:2: ", 0), 0u) << error_of("points = 100\npoints = 3\n");
    EXPECT_EQ(error_of("points = 100\n\nbonus = 3\n"), "course.toml:3: unknown key bonus (points, not_applicable, [results], [task.T], [weight], [visibility], [count])");
    EXPECT_EQ(error_of("points = 100\n[visibility]\n\"*\" = \"secret\"\n"),
              "course.toml:3: visibility \"*\" must be one of visible, hidden, after_due_date or after_published");
    EXPECT_EQ(error_of("points = 100\n[weight]\n\"a\" = -1\n"), "course.toml:3: weight \"a\" must be a number >= 0");
    EXPECT_EQ(error_of("points = 100\n[weight]\n\"a\" = \"heavy\"\n"), "course.toml:3: weight \"a\" must be a number >= 0");
    EXPECT_EQ(error_of("points = 0\n"), "course.toml:1: points must be a positive number of points");
    EXPECT_EQ(error_of("points = 1\n[task.toon]\npoints = 3\n").rfind("course.toml:2: [task.toon]: not one of", 0), 0u);
    EXPECT_EQ(error_of("points = 1\n[task.phong]\npts = 3\n"), "course.toml:3: unknown key task.phong.pts (points)");
    EXPECT_EQ(error_of("points = 1\n[count]\n\"a\" = 1\n"), "course.toml:3: count \"a\" must be true or false");
    EXPECT_EQ(error_of("points = 1\nnot_applicable = \"ignored\"\n"), "course.toml:2: not_applicable must be \"spread\" or \"passed\"");
    EXPECT_EQ(error_of("points = 1\n[results]\nvisibility = \"public\"\n"),
              "course.toml:3: results.visibility must be one of visible, hidden, after_due_date or after_published");
    EXPECT_EQ(error_of("[weight]\n\"a\" = 1\n"), "course.toml:1: no points: say the total with points = N (or per task with [task.T] points = N)");
    const CourseFile only_phong = parse_course_text("[task.phong]\npoints = 3\n", "course.toml");
    EXPECT_THROW(check_course_task(only_phong, "lambert"), InputError);
    EXPECT_NO_THROW(check_course_task(only_phong, "phong"));
}

// 26 cases of which the mesh ones may be n/a, a project scene or not, point-light cases n/a for a directional shader.
std::vector<CaseForScore> shape(bool project, bool meshes, bool directional_only, size_t failing) {
    std::vector<CaseForScore> v;
    for (int i = 0; i < 24; ++i) {
        const bool point = i % 3 == 0;
        v.push_back({fmt::format("phong/{}case-{}", i < 12 ? "stiff/" : "", i),
                     directional_only && point ? Kind::not_applicable : Kind::passed});
    }
    v.push_back({"phong/teapot", meshes ? Kind::passed : Kind::not_applicable});
    v.push_back({"phong/bunny", meshes ? Kind::passed : Kind::not_applicable});
    for (size_t k = 0, i = 0; k < failing && i < v.size(); ++i)
        if (v[i].kind == Kind::passed) {
            v[i].kind = Kind::failed;
            ++k;
        }
    if (project) v.push_back({"project/lab3", Kind::passed});
    return v;
}

double sum_max(const CourseScore& s) {
    double t = 0;
    for (const auto& c : s.cases) t += c.max_points;
    return t;
}

TEST(CourseScore, TheTotalIsTheSameForEverySubmissionShape) {
    for (const char* na : {"spread", "passed"}) {
        const CourseFile c = parse_course_text(fmt::format("points = 100\nnot_applicable = \"{}\"\n[weight]\n\"phong/stiff/*\" = 0.5\n", na), "c.toml");
        for (bool project : {false, true})
            for (bool meshes : {false, true})
                for (bool directional : {false, true}) {
                    const auto s = score_cases(c, "phong", shape(project, meshes, directional, 0));
                    SCOPED_TRACE(fmt::format("{} project {} meshes {} directional {}", na, project, meshes, directional));
                    EXPECT_EQ(s.total, 100);
                    EXPECT_NEAR(sum_max(s), 100, 1e-9);
                    EXPECT_EQ(s.earned, 100);  // every case it can take passes: full marks, as PASS says
                    const auto failing = score_cases(c, "phong", shape(project, meshes, directional, 3));
                    EXPECT_LT(failing.earned, 100);
                    EXPECT_NEAR(sum_max(failing), 100, 1e-9);
                }
    }
}

TEST(CourseScore, WeightsAndNotApplicableRules) {
    const std::vector<CaseForScore> cases = {{"t/a", Kind::passed}, {"t/b", Kind::failed}, {"t/stiff/c", Kind::not_applicable},
                                             {"project/p", Kind::failed}};
    const CourseFile spread = parse_course_text("points = 10\n[weight]\n\"t/a\" = 3\n\"t/stiff/*\" = 1\n", "c.toml");
    const auto s = score_cases(spread, "t", cases);
    EXPECT_DOUBLE_EQ(s.cases[0].max_points, 7.5);  // 3 of the applicable weight 4
    EXPECT_DOUBLE_EQ(s.cases[1].max_points, 2.5);
    EXPECT_DOUBLE_EQ(s.cases[2].max_points, 0.0);  // n/a, its share spread
    EXPECT_FALSE(s.cases[3].counted);
    EXPECT_DOUBLE_EQ(s.earned, 7.5);
    const CourseFile passed = parse_course_text("points = 10\nnot_applicable = \"passed\"\n[weight]\n\"t/a\" = 3\n", "c.toml");
    const auto p = score_cases(passed, "t", cases);
    EXPECT_DOUBLE_EQ(p.cases[2].max_points, 2.0);  // 1 of 5
    EXPECT_DOUBLE_EQ(p.cases[2].points, 2.0);
    EXPECT_DOUBLE_EQ(p.earned, 8.0);
    // Nothing applicable: nothing earned (glint check calls it an input error anyway).
    EXPECT_EQ(score_cases(spread, "t", {{"t/a", Kind::not_applicable}}).earned, 0);
}

// Gradescope's documented results.json (Autograder Specifications): the keys it
// reads, their types and its enumerations. Returns what is wrong, "" when nothing.
std::string schema_errors(const json& j) {
    static const std::set<std::string> top = {"score", "execution_time", "output", "output_format", "test_output_format",
                                              "test_name_format", "visibility", "stdout_visibility", "extra_data", "tests",
                                              "leaderboard"};
    static const std::set<std::string> test_keys = {"score", "max_score", "status", "name", "name_format", "number",
                                                    "output", "output_format", "tags", "visibility", "extra_data"};
    static const std::set<std::string> formats = {"text", "html", "simple_format", "md", "ansi"};
    static const std::set<std::string> visibilities = {"hidden", "after_due_date", "after_published", "visible"};
    std::string e;
    if (!j.is_object()) return "not an object";
    for (const auto& [k, v] : j.items()) {
        if (!top.count(k)) e += "unknown top-level key " + k + "; ";
    }
    if (j.contains("score") && !j["score"].is_number()) e += "score not a number; ";
    if (j.contains("execution_time") && !j["execution_time"].is_number()) e += "execution_time not a number; ";
    for (const char* k : {"output", "output_format", "test_output_format", "visibility", "stdout_visibility"})
        if (j.contains(k) && !j[k].is_string()) e += std::string(k) + " not a string; ";
    for (const char* k : {"output_format", "test_output_format"})
        if (j.contains(k) && j[k].is_string() && !formats.count(j[k])) e += std::string(k) + " unknown; ";
    for (const char* k : {"visibility", "stdout_visibility"})
        if (j.contains(k) && j[k].is_string() && !visibilities.count(j[k])) e += std::string(k) + " unknown; ";
    if (!j.contains("tests") || !j["tests"].is_array()) return e + "no tests array; ";
    bool all_scored = true;
    for (const auto& t : j["tests"]) {
        if (!t.is_object()) {
            e += "a test is not an object; ";
            continue;
        }
        for (const auto& [k, v] : t.items())
            if (!test_keys.count(k)) e += "unknown test key " + k + "; ";
        if (!t.contains("score")) all_scored = false;
        for (const char* k : {"score", "max_score"})
            if (t.contains(k) && !t[k].is_number()) e += std::string("test ") + k + " not a number; ";
        for (const char* k : {"name", "number", "output", "output_format", "visibility", "status"})
            if (t.contains(k) && !t[k].is_string()) e += std::string("test ") + k + " not a string; ";
        if (t.contains("status") && t["status"] != "passed" && t["status"] != "failed") e += "test status unknown; ";
        if (t.contains("output_format") && !formats.count(t["output_format"])) e += "test output_format unknown; ";
        if (t.contains("visibility") && !visibilities.count(t["visibility"])) e += "test visibility unknown; ";
        if (t.contains("tags") && (!t["tags"].is_array() || std::any_of(t["tags"].begin(), t["tags"].end(),
                                                                        [](const json& x) { return !x.is_string(); })))
            e += "test tags not strings; ";
    }
    if (!j.contains("score") && !all_scored) e += "no score at the top or on every test; ";
    return e;
}

double tests_max(const json& j) {
    double t = 0;
    for (const auto& x : j["tests"]) t += x.value("max_score", 0.0);
    return t;
}

TEST(GradescopeSchema, TheCheckerItselfRejectsWhatGradescopeWouldNot) {
    EXPECT_NE(schema_errors(json{{"score", "ten"}, {"tests", json::array()}}), "");
    EXPECT_NE(schema_errors(json{{"score", 1}, {"tests", {{{"status", "ok"}}}}}), "");
    EXPECT_NE(schema_errors(json{{"score", 1}, {"visibility", "public"}, {"tests", json::array()}}), "");
    EXPECT_NE(schema_errors(json{{"score", 1}, {"tests", {{{"extra", 1}}}}}), "");
    EXPECT_EQ(schema_errors(json{{"score", 1}, {"tests", json::array()}}), "");
}

TEST(GradescopeSchema, ResultsFollowItWithAndWithoutACourseFile) {
    const CourseFile course = parse_course_text(
        "points = 50\n[results]\nvisibility = \"after_published\"\n[visibility]\n\"phong/teapot\" = \"hidden\"\n", "c.toml");
    for (const CourseFile* c : {static_cast<const CourseFile*>(nullptr), &course}) {
        for (const RunReport& r : {test::checked_report(), test::rejected_report(), test::cannot_check_report()}) {
            const json j = json::parse(gradescope_text(r, c));
            SCOPED_TRACE(j.dump(1));
            EXPECT_EQ(schema_errors(j), "");
            EXPECT_EQ(j["output_format"], "md");
            for (const auto& t : j["tests"]) EXPECT_EQ(t["output_format"], "md");
            // Nothing names a path in the container: the student never sees it.
            const std::string text = j.dump();
            EXPECT_EQ(text.find("/autograder"), std::string::npos);
            EXPECT_EQ(text.find("result.png"), std::string::npos);
            EXPECT_EQ(text.find("index.html"), std::string::npos);
            if (c) {
                EXPECT_NEAR(tests_max(j), 50, 1e-3);  // the tests always add up to the total
                EXPECT_EQ(j["visibility"], "after_published");
                EXPECT_EQ(j["stdout_visibility"], "hidden");
            }
        }
        const json e = json::parse(gradescope_input_error_text("check", "phong", "no shaders: expected one *.vert", c));
        EXPECT_EQ(schema_errors(e), "");
        if (c) {
            EXPECT_NEAR(tests_max(e), 50, 1e-3);
        }
    }
    const json j = json::parse(gradescope_text(test::checked_report(), &course));
    EXPECT_EQ(j["tests"].size(), test::checked_report().cases.size());  // n/a included, worth nothing
    bool saw_hidden = false;
    for (const auto& t : j["tests"])
        if (t["name"] == "phong/teapot") saw_hidden = t["visibility"] == "hidden";
    EXPECT_TRUE(saw_hidden);
    EXPECT_EQ(j["tests"][0]["tags"], json::array({"phong"}));
}

TEST(GradescopeMarkdown, StudentTextIsNeitherMarkupNorAFenceBreaker) {
    EXPECT_EQ(markdown_text("<b>[x](javascript:1)</b> & *y*"),
              "&lt;b&gt;\\[x\\](javascript:1)&lt;/b&gt; &amp; \\*y\\*");
    const std::string block = markdown_code("a ```` b");
    EXPECT_EQ(block.rfind("`````text\n", 0), 0u) << block;  // longer than any run inside
    EXPECT_EQ(block.find('\x1b'), std::string::npos);
    EXPECT_EQ(markdown_code("x\x1b[31m").find('\x1b'), std::string::npos);
}

TEST(ClassIndex, EscapesHostileNamesAndDiagnoses) {
    ClassRow hostile;
    hostile.name = "<script>alert(1)</script>\\x1b[31m";
    hostile.href = url_path({"<script>alert(1)</script>\x1b[31m", "report", "index.html"});
    hostile.verdict = "fail";
    hostile.diagnosis = "<img src=x onerror=alert(1)> \x1b[2J";
    hostile.failed_cases = {"lambert/sphere-point"};
    ClassRow ok;
    ok.name = "alice";
    ok.href = "alice/report/index.html";
    ok.verdict = "pass";
    const std::string h = class_index_html("lambert", {hostile, ok});
    EXPECT_EQ(h.find("<script"), std::string::npos);
    EXPECT_EQ(h.find("<img"), std::string::npos);
    EXPECT_EQ(h.find('\x1b'), std::string::npos);
    EXPECT_NE(h.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
    EXPECT_NE(h.find("href=\"%3Cscript%3Ealert%281%29%3C%2Fscript%3E%1B%5B31m/report/index.html\""), std::string::npos) << h;
    EXPECT_EQ(h.find("http:"), std::string::npos);  // nothing from the network
    EXPECT_EQ(h.find("https:"), std::string::npos);
    EXPECT_EQ(h.find("<link"), std::string::npos);
    EXPECT_NE(h.find("<a class=\"name\" href=\"alice/report/index.html\">alice</a>"), std::string::npos);
    EXPECT_NE(h.find("<code>lambert/sphere-point</code></td><td class=\"n\">1</td>"), std::string::npos);
}

TEST(Shards, SpecsAndTheirShares) {
    EXPECT_EQ(parse_shard_spec("2/3").index, 2u);
    for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "1", "1/2/3", "-1/2", "1/ 2", ""})
        EXPECT_THROW(parse_shard_spec(bad), InputError) << bad;
    std::vector<Submission> all(7);
    for (size_t i = 0; i < all.size(); ++i) all[i].name = std::to_string(i);
    std::set<std::string> seen;
    for (size_t k = 1; k <= 3; ++k)
        for (const auto& s : shard_of(all, {k, 3})) EXPECT_TRUE(seen.insert(s.name).second) << s.name;
    EXPECT_EQ(seen.size(), all.size());
    EXPECT_EQ(shard_of(all, {1, 3}).size(), 3u);
    EXPECT_EQ(shard_of(all, {3, 3}).size(), 2u);
}

}  // namespace
}  // namespace glint
