#pragma once
// --bind NAME=EXPRESSION: a uniform fed by a small product of scene
// quantities, for shaders whose inputs are components or combinations of the
// contract's (a light position as three floats, colours in 0-255, a light
// direction pointing from the light, one ambient colour ka * objectColor * lightColor):
//
//   expression := ['-'] factor ('*' factor)*
//   factor     := NUMBER | SEMANTIC ['.' COMPONENTS]
//
// SEMANTIC is a semantic's name as --bind takes it, spaces included, in
// optional quotes ("Light Position".x, Light Position.x); COMPONENTS is one to
// four of xyzw or rgba. Vector factors must have one size; a scalar scales.
// Examples: Light Position.x  |  255*Object Color  |  -Light Direction  |
// Ambient*Object Color*Light Color.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/semantics.hpp"

namespace glint {

class BindExpression {
public:
    // Throws InputError naming `label` (e.g. "--bind uAmbient=..."), what is
    // wrong and, under the expression, a caret where parsing stopped.
    static BindExpression parse(std::string_view text, std::string_view label);

    int size() const { return size_; }  // components of the result: 1 to 4
    const std::string& text() const { return text_; }
    std::vector<const Semantic*> semantics() const;
    // The w a vec3 result takes in a vec4 uniform: that of its vector
    // semantics (a point 1, a direction 0, a colour 1) when they agree.
    std::optional<double> vec4_w() const;
    // nullopt when the scene does not define one of its semantics.
    std::optional<std::vector<double>> evaluate(const Scene& scene) const;

private:
    struct Factor {
        double number = 1.0;
        const Semantic* semantic = nullptr;
        std::vector<int> components;  // empty: all of the semantic's
        int size = 1;
    };
    std::string text_;
    bool negated_ = false;
    std::vector<Factor> factors_;
    int size_ = 1;
};

}  // namespace glint
