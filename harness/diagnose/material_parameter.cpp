#include "diagnose/material_parameter.hpp"

#include <array>

namespace glint {
namespace {

constexpr std::array kParameters{Parameter::ka, Parameter::kd, Parameter::ks, Parameter::shininess};
constexpr std::array kDeviations{Deviation::ambient_added,    Deviation::ambient_missing,      Deviation::ambient_scaled,
                                 Deviation::diffuse_missing,  Deviation::diffuse_scaled,       Deviation::kd_ks_swapped,
                                 Deviation::shininess_hard_coded, Deviation::shininess_off,    Deviation::specular_missing,
                                 Deviation::specular_scaled,  Deviation::specular_tinted};

}  // namespace

std::string_view parameter_name(Parameter p) {
    switch (p) {
        case Parameter::ka: return "ka";
        case Parameter::kd: return "kd";
        case Parameter::ks: return "ks";
        case Parameter::shininess: return "shininess";
    }
    return "?";
}

std::optional<Parameter> parse_parameter(std::string_view name) {
    for (Parameter p : kParameters)
        if (parameter_name(p) == name) return p;
    return std::nullopt;
}

std::string_view deviation_name(Deviation d) {
    switch (d) {
        case Deviation::ambient_added: return "ambient-added";
        case Deviation::ambient_missing: return "ambient-missing";
        case Deviation::ambient_scaled: return "ambient-scaled";
        case Deviation::diffuse_missing: return "diffuse-missing";
        case Deviation::diffuse_scaled: return "diffuse-scaled";
        case Deviation::kd_ks_swapped: return "kd-ks-swapped";
        case Deviation::shininess_hard_coded: return "shininess-hard-coded";
        case Deviation::shininess_off: return "shininess-off";
        case Deviation::specular_missing: return "specular-missing";
        case Deviation::specular_scaled: return "specular-scaled";
        case Deviation::specular_tinted: return "specular-tinted";
    }
    return "?";
}

std::optional<Deviation> parse_deviation(std::string_view name) {
    for (Deviation d : kDeviations)
        if (deviation_name(d) == name) return d;
    return std::nullopt;
}

Deviation deviation_of(Parameter p, double ratio) {
    const bool missing = ratio < 0.1;
    switch (p) {
        case Parameter::ka: return missing ? Deviation::ambient_missing : Deviation::ambient_scaled;
        case Parameter::kd: return missing ? Deviation::diffuse_missing : Deviation::diffuse_scaled;
        case Parameter::ks: return missing ? Deviation::specular_missing : Deviation::specular_scaled;
        case Parameter::shininess: return Deviation::shininess_off;
    }
    return Deviation::shininess_off;
}

}  // namespace glint

namespace glint {

MistakeWords words_of(Deviation d) {
    using E = RepairEdit;
    switch (d) {
        case Deviation::ambient_added:
            return {"an ambient term is added, which Lambert's model does not have: the unlit side is not black",
                    "drop the ambient term: the colour is objectColor * max(dot(n, l), 0.0)", {E::remove_ambient}};
        case Deviation::ambient_missing:
            return {"the ambient term is missing", "add the ambient term ka * lightColor * objectColor to the colour",
                    {E::add_ambient}};
        case Deviation::ambient_scaled:
            return {"the ambient term has the wrong strength", "multiply the ambient term by ka, and by nothing else",
                    {E::remove_ambient, E::remove_factor, E::swap_uniform, E::add_factor}};
        case Deviation::diffuse_missing:
            return {"the diffuse term is missing",
                    "add the diffuse term kd * max(dot(n, l), 0.0) * lightColor * objectColor to the colour",
                    {E::add_factor}};
        case Deviation::diffuse_scaled:
            return {"the diffuse term has the wrong strength", "multiply the diffuse term by kd, and by nothing else",
                    {E::remove_ambient, E::remove_factor, E::swap_uniform, E::add_factor}};
        case Deviation::kd_ks_swapped:
            return {"kd and ks are swapped: the diffuse term is weighted by ks and the specular term by kd",
                    "multiply the diffuse term by kd and the specular term by ks", {E::swap_uniform}};
        case Deviation::shininess_hard_coded:
            return {"the shininess is hard-coded: the highlight has the same size whatever the case's shininess",
                    "use the shininess uniform as the exponent of pow, not a number written in the shader",
                    {E::literal_to_uniform}};
        case Deviation::shininess_off:
            return {"the highlight has the wrong size: the exponent of pow is not the shininess itself",
                    "make the exponent of pow the shininess uniform itself: not scaled, not another uniform",
                    {E::literal_to_uniform, E::swap_uniform}};
        case Deviation::specular_missing:
            // words_of knows no task: the advice names both dot products.
            return {"the specular term is missing",
                    "add the specular term ks * pow(max(dot(r, v), 0.0), shininess) * lightColor (for Blinn-Phong, "
                    "dot(n, h) with h = normalize(l + v))",
                    {E::add_factor}};
        case Deviation::specular_scaled:
            return {"the specular term has the wrong strength", "multiply the specular term by ks, and by nothing else",
                    {E::remove_ambient, E::remove_factor, E::swap_uniform, E::add_factor}};
        case Deviation::specular_tinted:
            return {"the highlight has the wrong colour: it is not the light's colour (the specular term is "
                    "multiplied by another colour, such as the object colour)",
                    "colour the specular term by lightColor only",
                    {E::remove_factor}};
    }
    return {"?", "?", {}};
}

}  // namespace glint
