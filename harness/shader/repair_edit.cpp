#include "shader/repair_edit.hpp"

#include <array>
#include <utility>

namespace glint {
namespace {

constexpr std::array<std::pair<RepairEdit, std::string_view>, 19> kNames{{
    {RepairEdit::normalize_read, "normalize-read"},
    {RepairEdit::swap_reflect_arguments, "swap-reflect-arguments"},
    {RepairEdit::negate_reflect_incident, "negate-reflect-incident"},
    {RepairEdit::reverse_difference, "reverse-difference"},
    {RepairEdit::swap_uniform, "swap-uniform"},
    {RepairEdit::literal_to_uniform, "literal-to-uniform"},
    {RepairEdit::add_factor, "add-factor"},
    {RepairEdit::remove_factor, "remove-factor"},
    {RepairEdit::add_ambient, "add-ambient"},
    {RepairEdit::remove_ambient, "remove-ambient"},
    {RepairEdit::clamp_dot, "clamp-dot"},
    {RepairEdit::inverse_transpose_normal, "inverse-transpose-normal"},
    {RepairEdit::alpha_one, "alpha-one"},
    {RepairEdit::drop_gamma_pow, "drop-gamma-pow"},
    {RepairEdit::change_space, "change-space"},
    {RepairEdit::swap_variable, "swap-variable"},
    {RepairEdit::negate_vector, "negate-vector"},
    {RepairEdit::drop_flat_qualifier, "drop-flat-qualifier"},
    {RepairEdit::move_between_stages, "move-between-stages"},
}};

}  // namespace

std::string_view repair_edit_name(RepairEdit e) {
    for (const auto& [edit, name] : kNames)
        if (edit == e) return name;
    return "?";
}

std::optional<RepairEdit> parse_repair_edit(std::string_view name) {
    for (const auto& [edit, n] : kNames)
        if (n == name) return edit;
    return std::nullopt;
}

}  // namespace glint
