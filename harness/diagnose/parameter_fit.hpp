#pragma once
// Many mistakes are a wrong number, not a wrong structure: the ambient term
// left out or counted twice, k_d scaled, the exponent off. The fit explains a
// student's image as a combination of the reference's own term images,
// per colour channel:
//     shown_c = a_c * 1 + d_c * <n,l> + s_c * <r,v>^s'      (<n,h> for Blinn-Phong)
// linear in (a_c, d_c, s_c) for a fixed exponent s', with a one-dimensional
// search over s'. It reuses the case's rasterisation and the reference
// geometry's samples, on fully covered pixels whose channel is not clamped.
#include <optional>
#include <string>
#include <vector>

#include "case/tolerance.hpp"
#include "diagnose/material_parameter.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/scene.hpp"
#include "util/image.hpp"

namespace glint {

struct FittedParameter {
    Parameter parameter = Parameter::ka;
    double fitted = 0.0;
    double expected = 0.0;   // the case's value
    bool determined = true;  // the case's images tell it apart from the other terms
    double ratio() const { return expected != 0.0 ? fitted / expected : 0.0; }
};

struct ParameterFit {
    std::vector<FittedParameter> parameters;
    double specular_tint = 0.0;   // 1 - cosine between the fitted specular colour and the light's (0: no tint)
    double rmse = 0.0;            // LSB, the fit's residual over the fitted pixels
    double failing_fraction = 0.0;  // fitted pixels beyond tolerance
    size_t pixels = 0;
    // Enough unclamped pixels fitted, a parameter told apart, the residual within
    // tolerance at 99 % of the pixels and measurably closer than every accepted formulation.
    bool explains = false;
    std::vector<Deviation> deviations;  // empty: the parameters are the case's

    const FittedParameter* find(Parameter p) const;
    // "ka fitted 0.00, case 0.10: the ambient term is missing; shininess ≈ 29, case 32"
    std::string text() const;
};

// nullopt when too few pixels can be fitted (the object is tiny or saturated).
std::optional<ParameterFit> fit_parameters(const Scene& scene, const ReferenceImage& reference, const Rgba8Image& shown,
                                           const Tolerance& tolerance, double closest_accepted_rmse);

}  // namespace glint
