#include "compare/student_image.hpp"

#include <utility>

#include "compare/shown_image.hpp"

namespace glint {

StudentImage student_image(FloatImage raw, const Rgba8Image& model_pass) {
    Rgba8Image shown = model_pass.width ? shown_image(model_pass) : shown_image(raw);
    return {std::move(raw), std::move(shown)};
}

}  // namespace glint
