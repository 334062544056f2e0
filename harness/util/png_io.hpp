#pragma once
// PNG files through libpng. Images are stored top-down, as every viewer
// expects; glint's images are bottom-up (GL rows), so writers flip and the
// reader flips back. Files are written to a temporary name and renamed, so a
// killed run never leaves half a PNG.
#include <array>
#include <cstdint>
#include <filesystem>

#include "util/image.hpp"

namespace glint {

using Rgba16Image = Image<std::array<uint16_t, 4>>;

void write_png(const std::filesystem::path& path, const Rgba8Image& image);
void write_png16(const std::filesystem::path& path, const Rgba16Image& image);
// Reads 8- or 16-bit RGB(A) PNGs, widening to 16 bits. Throws InputError.
Rgba16Image read_png16(const std::filesystem::path& path);

}  // namespace glint
