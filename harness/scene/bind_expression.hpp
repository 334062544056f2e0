#pragma once
// --bind NAME=EXPRESSION: a uniform fed by a small product of scene
// quantities, for shaders whose inputs are components or combinations of the
// contract's (a light position as three floats, colours in 0-255, a light
// direction pointing from the light, one ambient colour ka * objectColor *
// lightColor, a light in eye space, a view-projection matrix):
//
//   expression := ['-'] factor (('*' | '/') factor)*
//   factor     := NUMBER | SEMANTIC ['.' COMPONENTS]
//
// SEMANTIC is a semantic's name as --bind takes it, spaces included, in
// optional quotes ("Light Position".x, Light Position.x); COMPONENTS is one to
// four of xyzw or rgba (not on a matrix). It is evaluated left to right, as
// GLSL does: a scalar scales anything; vectors of one size multiply or divide
// component by component; a matrix times a vector or a matrix of its size is
// the linear-algebra product (column vectors: write the matrix first). A mat4
// times a vec3 semantic gives a vec4, the vec3 taking the w of its vec4 form: 1
// for a position (View Matrix*Light Position is the light in eye space), 0 for
// a direction; a vec3 uniform takes that product's xyz. A vector or matrix
// divided by a scalar is each component divided; dividing by a vector or by a
// matrix is an error. Examples: Light Position.x  |  255*Object Color  |
// -Light Direction  |  Ambient*Object Color*Light Color  |  View Matrix*Light
// Position  |  Projection Matrix*View Matrix  |  Light Position/2  |  1/Shininess.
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

    int size() const { return size_; }  // components of the result: 1 to 4, 9 (a mat3) or 16 (a mat4)
    bool matrix() const { return matrix_; }
    // A mat4 times a vec3: a vec4 whose xyz a vec3 uniform takes.
    bool transformed_point() const { return transformed_point_; }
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
        int size = 1;                 // 1 to 4, or 9 / 16 for a matrix
        bool matrix = false;
        bool divide = false;  // '/' before it (the first factor: never)
        double w = 1.0;       // a vec3 a mat4 multiplies: its vec4 form's w
    };
    std::string text_;
    bool negated_ = false;
    std::vector<Factor> factors_;
    int size_ = 1;
    bool matrix_ = false;
    bool transformed_point_ = false;
};

}  // namespace glint
