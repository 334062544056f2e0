// The browser cross-check's pieces that need no browser: base64, reading a
// case's answer from the page, the page's escaping of untrusted shader text, and the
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
    const auto enc = [](std::string_view s) {
        return encode_base64(reinterpret_cast<const uint8_t*>(s.data()), s.size());
    };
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

TEST(BrowserResult, ReadsPixelsAndErrors) {
    const BrowserResult ok = browser_result(nlohmann::json{{"ok", true}, {"pixels", "AP8Afw=="}}, 1, 1);
    ASSERT_TRUE(ok.ok) << ok.error;
    ASSERT_EQ(ok.model_pass.pixels.size(), 1u);
    EXPECT_EQ(ok.model_pass.width, 1);
    EXPECT_EQ(ok.model_pass.pixels[0].g, 255);
    EXPECT_EQ(ok.model_pass.pixels[0].a, 127);
    const BrowserResult bad =
        browser_result(nlohmann::json{{"ok", false}, {"error", "fragment shader: 'x' : undeclared"}}, 1, 1);
    EXPECT_FALSE(bad.ok);
    EXPECT_EQ(bad.error, "fragment shader: 'x' : undeclared");
}

TEST(BrowserResult, TooFewPixelsOrNoAnswerIsAnError) {
    const BrowserResult short_image = browser_result(nlohmann::json{{"ok", true}, {"pixels", "AP8Afw=="}}, 2, 1);
    EXPECT_FALSE(short_image.ok);
    EXPECT_NE(short_image.error.find("4 bytes read back, expected 2x1"), std::string::npos) << short_image.error;
    EXPECT_FALSE(browser_result(nlohmann::json(), 1, 1).ok);
    EXPECT_FALSE(browser_result(nlohmann::json{{"ok", true}, {"pixels", "A?=="}}, 1, 1).ok);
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

TEST(BrowserPage, MeshesTravelAsFloat32Binary) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh->indices = {0, 1, 2};
    const std::string page = browser_page({{"v", ""}, {"f", ""}}, {{"c", 4, 4, mesh, {}, {}}});
    const float p[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const uint32_t i[3] = {0, 1, 2};
    EXPECT_NE(page.find(encode_base64(reinterpret_cast<const uint8_t*>(p), sizeof p)), std::string::npos);
    EXPECT_NE(page.find(encode_base64(reinterpret_cast<const uint8_t*>(i), sizeof i)), std::string::npos);
    EXPECT_EQ(page.find("[1.0,0.0,0.0"), std::string::npos);  // not as printed numbers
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

    // Two pixels from the edge: the background must be the clear colour in both.
    const auto wide = classes({Coverage::full, Coverage::full, Coverage::partial, Coverage::none, Coverage::none});
    const BrowserAgreement background = measure_agreement(row({100, 50, 0, 0, 0}), row({100, 50, 0, 0, 9}), wide, 2.0);
    EXPECT_EQ(background.background_differ, 1u);
    EXPECT_TRUE(background.implementation_dependent());
}

Image<Coverage> square(int n, Coverage c) {
    Image<Coverage> img(n, n);
    std::fill(img.pixels.begin(), img.pixels.end(), c);
    return img;
}

Rgba8Image grey_square(int n, uint8_t v) {
    Rgba8Image img(n, n);
    std::fill(img.pixels.begin(), img.pixels.end(), Rgba8{v, v, v, 255});
    return img;
}

// A difference beside an edge pixel is the rasteriser's (the depth test at a
// silhouette, a border pixel's owner), not the shader's; two pixels further in
// it counts.
TEST(Agreement, NextToAnEdgeIsTheRasterisersTwoPixelsInIsNot) {
    auto cov = square(5, Coverage::full);
    cov.at(0, 2) = Coverage::partial;
    const Rgba8Image ours = grey_square(5, 100);
    Rgba8Image theirs = ours;
    theirs.at(1, 2) = {140, 140, 140, 255};
    const BrowserAgreement near = measure_agreement(ours, theirs, cov, 2.0);
    EXPECT_EQ(near.near_edge_differ, 1u);
    EXPECT_FALSE(near.implementation_dependent());

    theirs = ours;
    theirs.at(3, 2) = {140, 140, 140, 255};
    const BrowserAgreement inside = measure_agreement(ours, theirs, cov, 2.0);
    EXPECT_EQ(inside.near_edge_differ, 0u);
    EXPECT_EQ(inside.full_differ, 1u);
    EXPECT_EQ(inside.max_flagged_lsb, 40);
    EXPECT_TRUE(inside.implementation_dependent());
}

// Beside an edge between two triangles of one surface the shading is
// continuous: only a silhouette's edge excuses its neighbours.
TEST(Agreement, OnlyASilhouettesEdgeExcusesItsNeighbours) {
    auto cov = square(5, Coverage::full);
    cov.at(0, 2) = Coverage::partial;
    const Rgba8Image ours = grey_square(5, 100);
    Rgba8Image theirs = ours;
    theirs.at(1, 2) = {140, 140, 140, 255};
    Image<uint8_t> silhouette(5, 5);
    const BrowserAgreement interior = measure_agreement(ours, theirs, cov, 2.0, {&silhouette, nullptr});
    EXPECT_EQ(interior.near_edge_differ, 0u);
    EXPECT_EQ(interior.full_differ, 1u);
    silhouette.at(0, 2) = 1;
    const BrowserAgreement rim = measure_agreement(ours, theirs, cov, 2.0, {&silhouette, nullptr});
    EXPECT_EQ(rim.near_edge_differ, 1u);
    EXPECT_FALSE(rim.implementation_dependent());
}

// A sharp step inside a face (a terminator) sampled a sub-pixel apart: the
// browser's pixel takes its neighbour's value. Within both 3x3 ranges, so not
// the shader's; a value outside the neighbourhood's range still is.
TEST(Agreement, ASubPixelShiftAtAStepIsInterpolationAValueOutsideTheRangeIsNot) {
    const auto cov = square(6, Coverage::full);
    Rgba8Image ours(6, 6);
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) ours.at(x, y) = x < 3 ? Rgba8{20, 20, 20, 255} : Rgba8{200, 200, 200, 255};
    Rgba8Image theirs = ours;
    theirs.at(3, 3) = {20, 20, 20, 255};  // the step one pixel later on this row
    const BrowserAgreement shifted = measure_agreement(ours, theirs, cov, 2.0);
    EXPECT_EQ(shifted.shift_differ, 1u);
    EXPECT_FALSE(shifted.implementation_dependent());

    theirs = ours;
    theirs.at(3, 3) = {255, 255, 255, 255};  // brighter than anything near it
    const BrowserAgreement brighter = measure_agreement(ours, theirs, cov, 2.0);
    EXPECT_EQ(brighter.shift_differ, 0u);
    EXPECT_EQ(brighter.full_differ, 1u);

    // A whole region gone dark (an uninitialised variable read as 0) is no shift.
    theirs = ours;
    for (int y = 0; y < 6; ++y)
        for (int x = 3; x < 6; ++x) theirs.at(x, y) = {0, 0, 0, 255};
    const BrowserAgreement dark = measure_agreement(ours, theirs, cov, 2.0);
    EXPECT_EQ(dark.full_differ, 18u);  // darker than anything near it in llvmpipe's image
    EXPECT_TRUE(dark.implementation_dependent());
}

// Where the case's own reference is undefined (pow(0, 0)), a difference is the
// case's; the same difference where the reference is defined is the shader's.
TEST(Agreement, WhereTheCasesReferenceIsUndefinedTheDifferenceIsTheCases) {
    const auto cov = square(5, Coverage::full);
    const Rgba8Image ours = grey_square(5, 100);
    Rgba8Image theirs = ours;
    for (int y = 1; y < 4; ++y)
        for (int x = 1; x < 4; ++x) theirs.at(x, y) = {180, 180, 180, 255};
    Image<uint8_t> undefined(5, 5);
    std::fill(undefined.pixels.begin(), undefined.pixels.end(), uint8_t(1));
    const BrowserAgreement at_undefined = measure_agreement(ours, theirs, cov, 2.0, {nullptr, &undefined});
    EXPECT_EQ(at_undefined.undefined_differ, 9u);
    EXPECT_FALSE(at_undefined.implementation_dependent());

    std::fill(undefined.pixels.begin(), undefined.pixels.end(), uint8_t(0));
    const BrowserAgreement defined = measure_agreement(ours, theirs, cov, 2.0, {nullptr, &undefined});
    EXPECT_EQ(defined.full_differ, 9u);
    EXPECT_TRUE(defined.implementation_dependent());
    const Image<uint8_t> wrong_size(4, 4);
    EXPECT_THROW(measure_agreement(ours, theirs, cov, 2.0, {nullptr, &wrong_size}), std::runtime_error);
}

TEST(Agreement, DifferentSizesAreAnError) {
    EXPECT_THROW(measure_agreement(row({1, 2}), row({1}), classes({Coverage::full, Coverage::full}), 2.0),
                 std::runtime_error);
}

}  // namespace
}  // namespace glint
