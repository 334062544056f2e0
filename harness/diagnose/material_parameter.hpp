#pragma once
// The material parameters the fit recovers, and the ways it finds them off, as
// values: the words are fixed in one place because `--json` (`fit.ka`,
// `deviations`), a corpus shader's fit.txt and the diagnosis's mistake
// ("ambient-missing+shininess-off") all read them.
#include <optional>
#include <string_view>
#include <vector>

#include "shader/repair_edit.hpp"

namespace glint {

enum class Parameter { ka, kd, ks, shininess };

// "ka", "kd", "ks", "shininess".
std::string_view parameter_name(Parameter p);
std::optional<Parameter> parse_parameter(std::string_view name);

// Declared in the order of their names: a diagnosis joins several deviations
// in this order, and it has always been the names' order.
enum class Deviation {
    ambient_added,         // Lambert: an ambient term the model has not
    ambient_missing,
    ambient_scaled,
    diffuse_missing,
    diffuse_scaled,
    kd_ks_swapped,         // the diffuse term weighted by ks, the specular by kd
    shininess_hard_coded,  // the same exponent in every case (the check's cases together, not one case)
    shininess_off,
    specular_missing,
    specular_scaled,
    specular_tinted,
};

// "ambient-missing", ..., "specular-tinted".
std::string_view deviation_name(Deviation d);
std::optional<Deviation> parse_deviation(std::string_view name);

// A fit outcome's words for a student, as a catalogue mistake has them
// (Formulation::description, advice, undone_by).
struct MistakeWords {
    std::string_view what;     // "the specular term is missing"
    std::string_view change;   // "add ks * pow(max(dot(r, v), 0.0), shininess) * lightColor to the colour"
    std::vector<RepairEdit> undone_by;
};
MistakeWords words_of(Deviation d);

// How a coefficient fitted at `ratio` times the case's is off: missing below a
// tenth of it, else scaled. An exponent has no "missing": it is only off.
Deviation deviation_of(Parameter p, double ratio);

}  // namespace glint
