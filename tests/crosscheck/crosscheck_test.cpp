// The browser cross-check's pieces that need no browser: base64, reading the
// dumped DOM back, the page's escaping of untrusted shader text, and the
// agreement measure by coverage class.
#include <gtest/gtest.h>

#include "crosscheck/agreement.hpp"
#include "crosscheck/browser_page.hpp"
#include "util/base64.hpp"

namespace glint {
namespace {

std::string text(const std::vector<uint8_t>& v) { return std::string(v.begin(), v.end()); }

TEST(Base64, DecodesWithAndWithoutPadding) {
    EXPECT_EQ(text(decode_base64("TWFu")), "Man");
    EXPECT_EQ(text(decode_base64("TWE=")), "Ma");
    EXPECT_EQ(text(decode_base64("TQ==")), "M");
    EXPECT_EQ(decode_base64("AP8Afw==").size(), 4u);
    EXPECT_EQ(decode_base64("AP8Afw==")[1], 255);
}

TEST(Base64, EncodesWithPaddingAndRoundTrips) {
    const auto enc = [](std::string_view s) { return encode_base64(reinterpret_cast<const uint8_t*>(s.data()), s.size()); };
    EXPECT_EQ(enc("Man"), "TWFu");
    EXPECT_EQ(enc("Ma"), "TWE=");
    EXPECT_EQ(enc("M"), "TQ==");
    EXPECT_EQ(enc(""), "");
    std::vector<uint8_t> all(256);
    for (size_t i = 0; i < all.size(); ++i) all[i] = uint8_t(i);
    EXPECT_EQ(decode_base64(encode_base64(all.data(), all.size())), all);
}

TEST(Base64, RejectsOtherCharacters) {
    EXPECT_THROW(decode_base64("TW<u"), std::runtime_error);
    EXPECT_THROW(decode_base64("T"), std::runtime_error);
}

TEST(BrowserDom, ReadsPixelsErrorsAndRenderer) {
    const std::string dom =
        "<html><head></head><body data-renderer=\"ANGLE (SwiftShader &amp; co)\" data-done=\"2\">"
        "<div id=\"glint-results\"><pre id=\"glint-case-0\" data-status=\"ok\">AP8Afw==</pre>"
        "<pre id=\"glint-case-1\" data-status=\"error\">fragment shader: 'x' : undeclared &lt;here&gt;</pre></div></body></html>";
    const BrowserRun run = parse_browser_dom(dom, 2);
    EXPECT_EQ(run.renderer, "ANGLE (SwiftShader & co)");
    EXPECT_TRUE(run.page_error.empty());
    ASSERT_EQ(run.cases.size(), 2u);
    ASSERT_TRUE(run.cases[0].ok);
    ASSERT_EQ(run.cases[0].model_pass.pixels.size(), 1u);
    EXPECT_EQ(run.cases[0].model_pass.pixels[0].g, 255);
    EXPECT_EQ(run.cases[0].model_pass.pixels[0].a, 127);
    EXPECT_FALSE(run.cases[1].ok);
    EXPECT_EQ(run.cases[1].error, "fragment shader: 'x' : undeclared <here>");
}

TEST(BrowserDom, AnUnfinishedScriptIsAPageError) {
    const BrowserRun run = parse_browser_dom("<html><body data-renderer=\"x\"><div></div></body></html>", 3);
    EXPECT_EQ(run.page_error, "the page's script did not finish");
    EXPECT_FALSE(run.cases.at(2).ok);
}

TEST(BrowserPage, ShaderTextCannotCloseTheDataBlock) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->indices = {0, 1, 2};
    ShaderPair shaders{{"a.vert", "#version 300 es\n// </script><script>alert(1)</script>\nvoid main(){}"},
                       {"a.frag", "#version 300 es\n<!-- x\nvoid main(){}"}};
    const std::string page = browser_page(shaders, {{"c", 4, 4, mesh, {}, {}}});
    EXPECT_EQ(page.find("alert(1)</script>"), std::string::npos);
    EXPECT_EQ(page.find("<!-- x"), std::string::npos);
    EXPECT_NE(page.find("\\u003c/script>"), std::string::npos);
    EXPECT_NE(page.find("default-src 'none'"), std::string::npos);
}

TEST(BrowserPage, UploadsTheFloatGlintUploads) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{0.1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->indices = {0, 1, 2};
    UniformValue u{"ka", Value{GlslType::float_, {0.1}}};
    const std::string page = browser_page({{"v", ""}, {"f", ""}}, {{"c", 4, 4, mesh, {}, {u}}});
    // 0.1 as a float32, widened: what static_cast<float>(0.1) uploads.
    EXPECT_NE(page.find("0.10000000149011612"), std::string::npos);
}

Image<Coverage> classes(std::initializer_list<Coverage> c) {
    Image<Coverage> img(int(c.size()), 1);
    std::copy(c.begin(), c.end(), img.pixels.begin());
    return img;
}

Rgba8Image row(std::initializer_list<uint8_t> reds) {
    Rgba8Image img(int(reds.size()), 1);
    size_t i = 0;
    for (uint8_t r : reds) img.pixels[i++] = {r, 0, 0, 255};
    return img;
}

TEST(Agreement, EdgesMayDifferFacesAndBackgroundMayNot) {
    const auto cov = classes({Coverage::full, Coverage::full, Coverage::partial, Coverage::none});
    const BrowserAgreement same = measure_agreement(row({100, 50, 0, 0}), row({102, 49, 200, 0}), cov, 2.0);
    EXPECT_EQ(same.max_full_lsb, 2);
    EXPECT_EQ(same.full_differ, 0u);
    EXPECT_EQ(same.edge_differ, 1u);
    EXPECT_EQ(same.max_edge_lsb, 200);
    EXPECT_FALSE(same.implementation_dependent());

    const BrowserAgreement face = measure_agreement(row({100, 50, 0, 0}), row({103, 50, 0, 0}), cov, 2.0);
    EXPECT_EQ(face.full_differ, 1u);
    EXPECT_TRUE(face.implementation_dependent());
    EXPECT_NE(agreement_warning(face).find("implementation-dependent"), std::string::npos);

    const BrowserAgreement background = measure_agreement(row({100, 50, 0, 0}), row({100, 50, 0, 9}), cov, 2.0);
    EXPECT_EQ(background.background_differ, 1u);
    EXPECT_TRUE(background.implementation_dependent());
}

TEST(Agreement, DifferentSizesAreAnError) {
    EXPECT_THROW(measure_agreement(row({1, 2}), row({1}), classes({Coverage::full, Coverage::full}), 2.0),
                 std::runtime_error);
}

}  // namespace
}  // namespace glint
