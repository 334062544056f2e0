#pragma once
// The knob a sweep varies and the values it takes: `--vary KNOB=V1,V2,...` or
// `--vary KNOB=FROM:TO:xFACTOR` (a geometric progression from FROM up to TO).
#include <string>
#include <string_view>
#include <vector>

#include "case/case_file.hpp"

namespace glint {

enum class Knob {
    tessellation,  // sphere: segments (rings = segments/2); torus: segments (sides = segments/2); cube, plane: subdivisions
    image_size,    // width = height
    shininess,     // the material's specular exponent
    scale,         // the model's scale, uniform: (s, s, s)
};

struct KnobSweep {
    Knob knob = Knob::tessellation;
    std::vector<double> values;  // ascending, distinct; whole numbers for integer knobs
};

std::string_view knob_name(Knob knob);  // "tessellation", "size", "shininess", "scale"
bool knob_is_integer(Knob knob);

// Throws InputError on an unknown knob, a malformed or empty list, a bad
// progression (FROM > TO, FACTOR <= 1), a value out of the knob's range, a
// fractional value for an integer knob or a value given twice.
KnobSweep parse_vary(std::string_view spec);

// The case with the knob set to `value`. Throws InputError where the knob does
// not apply to the case (tessellation of an OBJ mesh, shininess of a Lambert
// case) or the value is out of range for its mesh (a sphere needs 4 segments).
CaseFile apply_knob(const CaseFile& base, Knob knob, double value);

}  // namespace glint
