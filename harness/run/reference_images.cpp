#include "run/reference_images.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "util/error.hpp"

namespace glint {

Rgba16Image to_rgba16(const DoubleImage& image) {
    Rgba16Image out(image.width, image.height);
    for (size_t i = 0; i < image.size(); ++i)
        for (int c = 0; c < 4; ++c)
            out.pixels[i][size_t(c)] = uint16_t(std::lround(std::clamp(image.pixels[i][c], 0.0, 1.0) * 65535.0));
    return out;
}

std::filesystem::path reference_path(const std::filesystem::path& dir, const std::string& case_name) {
    return dir / (case_name + ".png");
}

size_t reference_drift(const DoubleImage& exact, const std::filesystem::path& dir, const std::string& case_name) {
    const auto path = reference_path(dir, case_name);
    if (!std::filesystem::exists(path))
        throw InputError(fmt::format("{}: expected image missing; run glint bless", path.string()));
    const Rgba16Image stored = read_png16(path);
    const Rgba16Image now = to_rgba16(exact);
    if (stored.width != now.width || stored.height != now.height) return now.size();
    size_t drift = 0;
    for (size_t i = 0; i < now.size(); ++i)
        for (size_t c = 0; c < 4; ++c)
            if (std::abs(int(stored.pixels[i][c]) - int(now.pixels[i][c])) > 1) {
                ++drift;
                break;
            }
    return drift;
}

void bless_reference(const DoubleImage& exact, const std::filesystem::path& dir, const std::string& case_name) {
    write_png16(reference_path(dir, case_name), to_rgba16(exact));
}

}  // namespace glint
