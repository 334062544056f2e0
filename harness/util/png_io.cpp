#include "util/png_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <png.h>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

// libpng prints its errors before jumping back; glint reports them itself.
void quiet_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void quiet_warning(png_structp, png_const_charp) {}

struct FileCloser {
    void operator()(FILE* f) const { if (f) std::fclose(f); }
};

[[noreturn]] void write_failed(const std::filesystem::path& path, const char* step, int err) {
    throw OutputError(fmt::format("{}: cannot write ({}: {})", path.string(), step, std::strerror(err)));
}

void write_rows(const std::filesystem::path& path, int width, int height, int bit_depth,
                const std::vector<std::vector<png_byte>>& rows_top_down) {
    AtomicFile out(path);
    std::unique_ptr<FILE, FileCloser> file(std::fopen(out.temp_path().c_str(), "wb"));
    if (!file) write_failed(path, "open", errno);
    // libpng's write errors (its fwrite failing on a full disk) come back here.
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quiet_error, quiet_warning);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        write_failed(path, "libpng", errno ? errno : EIO);
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), bit_depth, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (const auto& row : rows_top_down) png_write_row(png, row.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    // stdio buffers: the disk may only say it is full at the flush or the close.
    if (std::fflush(file.get()) != 0 || std::ferror(file.get())) write_failed(path, "write", errno ? errno : EIO);
    if (std::fclose(file.release()) != 0) write_failed(path, "close", errno);
    out.commit();
}

}  // namespace

void write_png(const std::filesystem::path& path, const Rgba8Image& image) {
    std::vector<std::vector<png_byte>> rows(static_cast<size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        auto& row = rows[size_t(image.height - 1 - y)];
        for (int x = 0; x < image.width; ++x) {
            const Rgba8& p = image.at(x, y);
            row.insert(row.end(), {p.r, p.g, p.b, p.a});
        }
    }
    write_rows(path, image.width, image.height, 8, rows);
}

void write_png16(const std::filesystem::path& path, const Rgba16Image& image) {
    std::vector<std::vector<png_byte>> rows(static_cast<size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        auto& row = rows[size_t(image.height - 1 - y)];
        for (int x = 0; x < image.width; ++x)
            for (uint16_t c : image.at(x, y)) row.insert(row.end(), {png_byte(c >> 8), png_byte(c & 0xff)});  // big-endian
    }
    write_rows(path, image.width, image.height, 16, rows);
}

Rgba16Image read_png16(const std::filesystem::path& path) {
    std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) throw InputError(fmt::format("{}: cannot read PNG", path.string()));
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, quiet_error, quiet_warning);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw InputError(fmt::format("{}: not a readable PNG", path.string()));
    }
    png_init_io(png, file.get());
    png_read_info(png, info);
    const int width = int(png_get_image_width(png, info)), height = int(png_get_image_height(png, info));
    const int depth = png_get_bit_depth(png, info);
    const int type = png_get_color_type(png, info);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (!(type & PNG_COLOR_MASK_ALPHA)) png_set_add_alpha(png, depth == 16 ? 0xffff : 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    const size_t stride = png_get_rowbytes(png, info);
    std::vector<png_byte> data(stride * size_t(height));
    std::vector<png_bytep> rows(static_cast<size_t>(height));
    for (int y = 0; y < height; ++y) rows[size_t(y)] = data.data() + size_t(y) * stride;
    png_read_image(png, rows.data());
    png_destroy_read_struct(&png, &info, nullptr);

    Rgba16Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const png_byte* row = rows[size_t(height - 1 - y)];
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c)
                image.at(x, y)[size_t(c)] = depth == 16 ? uint16_t(row[8 * x + 2 * c] << 8 | row[8 * x + 2 * c + 1])
                                                        : uint16_t(row[4 * x + c] * 257);
    }
    return image;
}

}  // namespace glint
