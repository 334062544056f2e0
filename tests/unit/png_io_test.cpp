// util/png_io.hpp: 16- and 8-bit PNGs, round trips and row order.
#include "util/png_io.hpp"

#include <vector>

#include <gtest/gtest.h>
#include <png.h>

#include "test_support.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

// Decodes `path` with libpng's simplified API as 8-bit RGBA, top row first,
// independently of glint's reader.
std::vector<uint8_t> decode_top_down_rgba8(const std::filesystem::path& path, int& width, int& height) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) return {};
    image.format = PNG_FORMAT_RGBA;
    std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return {};
    width = int(image.width);
    height = int(image.height);
    return pixels;
}

Rgba16Image gradient16(int w, int h) {
    Rgba16Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y) = {uint16_t(1000 * x + 7), uint16_t(20000 + 300 * y), uint16_t(65535 - 257 * (x + y)),
                            uint16_t(x == 0 && y == 0 ? 1 : 65535)};
    return img;
}

TEST(PngIo, Png16RoundTripsExactly) {
    test::ScratchDir dir;
    const Rgba16Image img = gradient16(5, 3);
    const auto path = dir.path() / "sub" / "img16.png";
    write_png16(path, img);
    const Rgba16Image back = read_png16(path);
    ASSERT_EQ(back.width, 5);
    ASSERT_EQ(back.height, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) EXPECT_EQ(back.at(x, y), img.at(x, y)) << x << "," << y;
}

TEST(PngIo, FileIsStoredTopDown) {
    // Pixel (0,0) is glint's bottom-left, so in the file it is the first pixel of the last row.
    test::ScratchDir dir;
    Rgba8Image img(2, 3, Rgba8{0, 0, 0, 255});
    img.at(0, 0) = {255, 0, 0, 255};  // bottom-left: red
    img.at(1, 2) = {0, 0, 255, 255};  // top-right: blue
    const auto path = dir.path() / "rows.png";
    write_png(path, img);
    int w = 0, h = 0;
    const std::vector<uint8_t> rgba = decode_top_down_rgba8(path, w, h);
    ASSERT_EQ(w, 2);
    ASSERT_EQ(h, 3);
    ASSERT_EQ(rgba.size(), size_t(2 * 3 * 4));
    const auto px = [&](int col, int row_from_top, int c) { return rgba[size_t((row_from_top * w + col) * 4 + c)]; };
    EXPECT_EQ(px(0, 2, 0), 255);  // red at the bottom-left of the file
    EXPECT_EQ(px(0, 0, 0), 0);
    EXPECT_EQ(px(1, 0, 2), 255);  // blue at the top-right
    EXPECT_EQ(px(1, 2, 2), 0);
}

TEST(PngIo, Png16RowOrderInTheFile) {
    test::ScratchDir dir;
    Rgba16Image img(1, 2, {0, 0, 0, 65535});
    img.at(0, 0) = {65535, 0, 0, 65535};  // bottom: red
    const auto path = dir.path() / "rows16.png";
    write_png16(path, img);
    int w = 0, h = 0;
    const std::vector<uint8_t> rgba = decode_top_down_rgba8(path, w, h);
    ASSERT_EQ(rgba.size(), 8u);
    EXPECT_EQ(rgba[0], 0);    // top row black
    EXPECT_EQ(rgba[4], 255);  // bottom row red
}

TEST(PngIo, EightBitReadsBackWidenedBy257) {
    test::ScratchDir dir;
    Rgba8Image img(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            img.at(x, y) = {uint8_t(40 * x + 1), uint8_t(100 + 50 * y), uint8_t(255 - x), uint8_t(x == 2 ? 128 : 255)};
    const auto path = dir.path() / "img8.png";
    write_png(path, img);
    const Rgba16Image back = read_png16(path);
    ASSERT_EQ(back.width, 3);
    ASSERT_EQ(back.height, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 4; ++c)
                EXPECT_EQ(back.at(x, y)[size_t(c)], uint16_t(img.at(x, y)[c] * 257)) << x << "," << y << " c" << c;
}

TEST(PngIo, MissingOrBrokenFileThrowsInputError) {
    test::ScratchDir dir;
    EXPECT_THROW(read_png16(dir.path() / "missing.png"), InputError);
    EXPECT_THROW(read_png16(dir.write("junk.png", "this is not a PNG file")), InputError);
}

}  // namespace
}  // namespace glint
