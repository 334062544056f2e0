#pragma once
// The student's render as glint judges it: the raw RGBA32F fragColor values,
// where NaN, Inf and values out of range still show, and what ShaderLabWeb's
// RGBA8 canvas shows of them, which is what is compared. A judgement needs
// both, always of the same render, so they travel as one.
#include "util/image.hpp"

namespace glint {

struct StudentImage {
    FloatImage raw;
    Rgba8Image shown;
};

// `model_pass`: the renderer's RGBA8 Model pass target, when it kept one (its
// fragments were not all opaque); empty, the target would hold the raw floats
// quantised, and the shown image is derived from those.
StudentImage student_image(FloatImage raw, const Rgba8Image& model_pass);

}  // namespace glint
