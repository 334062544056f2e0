#pragma once
// The kinds of edit the repair search (issue 20) makes on a student's own
// tokens. They live here, below the catalogue, because each catalogue mistake
// and each fit outcome names the kinds that undo it (`Formulation::undone_by`,
// `MistakeWords::undone_by`): the diagnosis orders the search, and a verified
// fix is the strongest evidence a diagnosis can have. One enumerator is one
// family of candidate edits; the search expands it at every place in the
// source where it applies (a token span with line and column).
#include <optional>
#include <string_view>

namespace glint {

enum class RepairEdit {
    normalize_read,            // wrap a read of an interpolated or normal-like vector in normalize()
    swap_reflect_arguments,    // reflect(a, b) -> reflect(b, a)
    negate_reflect_incident,   // reflect(a, n) -> reflect(-a, n)
    reverse_difference,        // a - b -> b - a where it forms a light or view vector
    swap_uniform,              // a uniform replaced by another of the same type (kd <-> ks, lightPosition <-> cameraPosition)
    literal_to_uniform,        // a literal replaced by the uniform the case varies (a hard-coded shininess)
    add_factor,                // a term multiplied by objectColor, lightColor, kd, ks or <n,l>
    remove_factor,             // such a factor dropped
    add_ambient,               // the ambient term added
    remove_ambient,            // the ambient term dropped
    clamp_dot,                 // dot(a, b) -> max(dot(a, b), 0.0)
    inverse_transpose_normal,  // a normal transformed by the inverse-transpose instead
    alpha_one,                 // the output's alpha set to 1.0
    drop_gamma_pow,            // pow(colour, vec3(1.0/2.2)) -> colour
    change_space,              // a position or direction multiplied by a matrix uniform (model, view), or that product dropped
    swap_variable,             // a variable replaced by another of its type (h -> l, the normal -> the position in dFdx)
    negate_vector,             // a vector negated, or its negation dropped (-lightDirection, a flipped face normal)
    drop_flat_qualifier,       // `flat` dropped from a varying, so it interpolates
    move_between_stages,       // a term computed in the other shader stage (per vertex <-> per fragment)
};

// "normalize-read", "swap-reflect-arguments", ...: JSON and the bench's tables.
std::string_view repair_edit_name(RepairEdit e);
std::optional<RepairEdit> parse_repair_edit(std::string_view name);

}  // namespace glint
