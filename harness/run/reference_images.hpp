#pragma once
// The expected images in references/: the CPU reference's exact-coverage image
// as 16-bit PNG, so the file keeps the reference's precision. `glint bless`
// writes them; every `glint run` checks the reference still reproduces them.
#include <filesystem>
#include <string>

#include "util/image.hpp"
#include "util/png_io.hpp"

namespace glint {

Rgba16Image to_rgba16(const DoubleImage& image);
std::filesystem::path reference_path(const std::filesystem::path& dir, const std::string& case_name);
// Pixels where a channel differs by more than one 16-bit step. Throws InputError when the file is missing.
size_t reference_drift(const DoubleImage& exact, const std::filesystem::path& dir, const std::string& case_name);
void bless_reference(const DoubleImage& exact, const std::filesystem::path& dir, const std::string& case_name);

}  // namespace glint
