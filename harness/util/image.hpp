#pragma once
// Images as every stage sees them: row 0 is the bottom row (GL's convention,
// what glReadPixels returns); PNG writers flip to top-down.
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace glint {

template <typename Pixel>
struct Image {
    int width = 0;
    int height = 0;
    std::vector<Pixel> pixels;

    Image() = default;
    Image(int w, int h, Pixel fill = Pixel{}) : width(w), height(h), pixels(size_t(w) * size_t(h), fill) {}
    Pixel& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    const Pixel& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    size_t size() const { return pixels.size(); }
};

using FloatImage = Image<glm::vec4>;    // raw fragColor values from an RGBA32F target
using DoubleImage = Image<glm::dvec4>;  // the CPU reference
struct Rgba8 {
    uint8_t r = 0, g = 0, b = 0, a = 0;
    uint8_t operator[](int i) const { return i == 0 ? r : i == 1 ? g : i == 2 ? b : a; }
};
using Rgba8Image = Image<Rgba8>;        // what ShaderLabWeb's RGBA8 canvas shows

}  // namespace glint
