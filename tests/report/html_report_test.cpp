#include "report/html_report.hpp"

#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <unistd.h>

#include "report/outcome_text.hpp"
#include "report_fixtures.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

class HtmlReport : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("glint-html-test-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    void touch(const fs::path& rel, std::string_view bytes = "png") {
        fs::create_directories((dir_ / rel).parent_path());
        std::ofstream(dir_ / rel, std::ios::binary) << bytes;
    }
    size_t count(const std::string& page, const std::string& what) {
        size_t n = 0;
        for (size_t at = page.find(what); at != std::string::npos; at = page.find(what, at + 1)) ++n;
        return n;
    }
    fs::path dir_;
};

TEST_F(HtmlReport, VerdictAndDiagnosisAtTheTopFailingCasesFirst) {
    const std::string page = html_report(test::checked_report(), dir_);
    const size_t verdict = page.find("id=\"verdict\">FAIL<");
    const size_t diagnosis = page.find("diagnosis: light vector reversed");
    const size_t failed = page.find("<section class=\"box failing\" id=\"case-phong-light-behind");
    const size_t timed_out = page.find("id=\"case-phong-teapot");
    const size_t error = page.find("id=\"case-phong-cube-offaxis-close");
    const size_t not_run = page.find("id=\"case-phong-plane-highlight");
    const size_t passed = page.find("id=\"case-phong-sphere-fine");
    const size_t na = page.find("id=\"case-phong-torus-directional");
    for (size_t at : {verdict, diagnosis, failed, timed_out, error, not_run, passed, na}) ASSERT_NE(at, std::string::npos);
    EXPECT_LT(verdict, diagnosis);
    EXPECT_LT(diagnosis, failed);
    EXPECT_LT(failed, timed_out);  // failing cases keep their order among themselves
    EXPECT_LT(timed_out, error);
    EXPECT_LT(error, not_run);
    EXPECT_LT(not_run, passed);
    EXPECT_LT(passed, na);
    // the numbers of the failed case
    EXPECT_NE(page.find("max <b>97.00</b> · RMSE <b>31.20</b> · p99 <b>80.00</b>"), std::string::npos);
    EXPECT_NE(page.find("<b>3021</b> of 16384 (18.44%)"), std::string::npos);
    EXPECT_NE(page.find("light vector reversed <span class=\"meta\">(light-reversed, RMSE 0.40 LSB)"), std::string::npos);
    EXPECT_NE(page.find("render 6.0 · reference 21.0 · compare 3.5 · diagnose 50.5"), std::string::npos);
    EXPECT_NE(page.find("matched</dt><dd>specular x objectColor"), std::string::npos);
}

// Each file holds a different RFC 4648 test vector, so the page shows which
// file each embedded image came from and that every padding length encodes.
TEST_F(HtmlReport, EmbedsOnlyImagesThatExistForCasesThatRendered) {
    touch("phong/light-behind/result.png", "f");
    touch("phong/light-behind/reference.png", "fo");
    touch("phong/light-behind/error.png", "foo");
    touch("phong/sphere-fine/result.png", "foobar");  // the other two are missing
    touch("phong/teapot/result.png", "fooba");        // a timed-out case: whatever is there is not this run's
    const std::string page = html_report(test::checked_report(), dir_);
    EXPECT_EQ(count(page, "<img "), 4u);
    EXPECT_EQ(count(page, "<img src=\"data:image/png;base64,"), 4u);
    EXPECT_NE(page.find("<img src=\"data:image/png;base64,Zg==\" alt=\"phong/light-behind: student's shader\">"),
              std::string::npos);
    EXPECT_NE(page.find("<img src=\"data:image/png;base64,Zm8=\" alt=\"phong/light-behind: CPU reference\">"),
              std::string::npos);
    EXPECT_NE(page.find("<img src=\"data:image/png;base64,Zm9v\" alt=\"phong/light-behind: error map\">"),
              std::string::npos);
    EXPECT_NE(page.find("<img src=\"data:image/png;base64,Zm9vYmFy\" alt=\"phong/sphere-fine: student's shader\">"),
              std::string::npos);
    EXPECT_EQ(page.find("Zm9vYmE="), std::string::npos);
    EXPECT_EQ(page.find("result.png"), std::string::npos);  // no file is named, let alone linked
}

TEST_F(HtmlReport, EmbedsEveryByteValue) {
    // High bytes (as char, negative) and a NUL must encode as unsigned octets.
    touch("phong/light-behind/result.png", std::string("\x89PNG\r\n\x1a\n\x00\xfb\xff", 11));
    const std::string page = html_report(test::checked_report(), dir_);
    EXPECT_NE(page.find("src=\"data:image/png;base64,iVBORw0KGgoA+/8=\""), std::string::npos);
}

// The page copied alone to another folder, as when it is mailed or uploaded:
// nothing in it may refer to a file (an image, a style sheet, a link) and the
// CSP allows none to load.
TEST_F(HtmlReport, PageAloneElsewhereReferencesNoFile) {
    for (const char* f : {"result.png", "reference.png", "error.png"}) touch(fs::path("phong/light-behind") / f);
    write_html_report(dir_, test::checked_report());
    const fs::path elsewhere = dir_.string() + "-elsewhere";
    fs::remove_all(elsewhere);
    fs::create_directories(elsewhere);
    fs::copy_file(dir_ / "index.html", elsewhere / "index.html");
    fs::remove_all(dir_);
    std::ifstream in(elsewhere / "index.html", std::ios::binary);
    const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    fs::remove_all(elsewhere);
    ASSERT_EQ(count(page, "<img "), 3u);
    size_t sources = 0;
    for (size_t at = page.find("src="); at != std::string::npos; at = page.find("src=", at + 1), ++sources)
        EXPECT_EQ(page.compare(at, 27, "src=\"data:image/png;base64,"), 0) << page.substr(at, 80);
    EXPECT_EQ(sources, 3u);
    for (size_t at = page.find("href="); at != std::string::npos; at = page.find("href=", at + 1))
        EXPECT_EQ(page.compare(at, 7, "href=\"#"), 0) << page.substr(at, 80);  // anchors within the page only
    EXPECT_EQ(page.find("url("), std::string::npos);
    EXPECT_EQ(page.find("@import"), std::string::npos);
    EXPECT_NE(page.find("content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'; script-src 'none'\""),
              std::string::npos);
}

TEST_F(HtmlReport, SelfContainedAndEscaped) {
    const std::string page = html_report(test::checked_report(), dir_);
    EXPECT_EQ(page.find("http://"), std::string::npos);
    EXPECT_EQ(page.find("https://"), std::string::npos);
    EXPECT_EQ(page.find("<script"), std::string::npos);
    EXPECT_EQ(page.find("<link"), std::string::npos);
    EXPECT_NE(page.find("Content-Security-Policy"), std::string::npos);
    EXPECT_NE(page.find("&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &#39;q&#39;"), std::string::npos);
    EXPECT_EQ(page.find('\x01'), std::string::npos);
    EXPECT_EQ(page.find('\xff'), std::string::npos);
}

TEST_F(HtmlReport, RejectedShaderShowsTheDiagnosticsWithTheQuotedLine) {
    const std::string page = html_report(test::rejected_report(), dir_);
    EXPECT_NE(page.find("id=\"verdict\">SHADER REJECTED<"), std::string::npos);
    EXPECT_NE(page.find("<code>shader.frag:22: <span class=\"error\">error</span>: &#39;&lt;script&gt;"),
              std::string::npos);
    EXPECT_NE(page.find("<pre class=\"src\">  22 |     fragColor = vec4(&lt;oops&gt; &amp;&amp; &quot;x&quot;);</pre>"),
              std::string::npos);
    EXPECT_EQ(page.find("<script"), std::string::npos);
    EXPECT_EQ(page.find("<h2>Cases</h2>"), std::string::npos);
}

// A compile hint (shader/compile_hints.hpp) shows beside its error, as in the terminal.
TEST_F(HtmlReport, RejectedShaderShowsTheCompileHint) {
    RunReport r = test::rejected_report();
    EXPECT_EQ(html_report(r, dir_).find("hint:"), std::string::npos);
    r.shaders[0].diagnostics[0].hint = "line 21 may be missing a ';' & <more>";
    const std::string page = html_report(r, dir_);
    const size_t error = page.find("<span class=\"error\">error</span>");
    const size_t hint = page.find("<p class=\"hint\">hint: line 21 may be missing a &#39;;&#39; &amp; &lt;more&gt;</p>");
    ASSERT_NE(hint, std::string::npos) << page;
    EXPECT_LT(error, hint);
}

TEST_F(HtmlReport, OddCaseNamesAreEscapedInAltText) {
    RunReport r = test::checked_report();
    r.cases[0].name = "odd name/\xC3\xA9\"x";
    touch(fs::path(r.cases[0].name) / "result.png");
    const std::string page = html_report(r, dir_);
    EXPECT_NE(page.find("<img src=\"data:image/png;base64,cG5n\" alt=\"odd name/\xC3\xA9&quot;x: student's shader\">"),
              std::string::npos);
}

TEST_F(HtmlReport, WritesIndexHtmlAtomically) {
    write_html_report(dir_, test::checked_report());
    ASSERT_TRUE(fs::exists(dir_ / "index.html"));
    size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
    EXPECT_EQ(files, 1u);  // no temporary left behind
}

TEST(OutcomeText, SanitiseKeepsValidUtf8AndReplacesTheRest) {
    EXPECT_EQ(sanitise_text("caf\xC3\xA9 \xE2\x9C\x93\t\n"), "caf\xC3\xA9 \xE2\x9C\x93\t\n");
    EXPECT_EQ(sanitise_text("a\x01" "b"), "a\xEF\xBF\xBD" "b");
    EXPECT_EQ(sanitise_text("\xff"), "\xEF\xBF\xBD");
    EXPECT_EQ(sanitise_text("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
    EXPECT_EQ(sanitise_text("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
    EXPECT_EQ(sanitise_text("\xE2\x9C"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // truncated
    EXPECT_EQ(escape_markup("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
}

}  // namespace
}  // namespace glint
