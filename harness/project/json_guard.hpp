#pragma once
// nlohmann::json::parse over untrusted text, bounded: a size cap, a nesting
// cap (checked by a linear scan before any value is built, so a file of
// 250 MiB of "[" costs no memory), and every nlohmann exception, a number
// such as 1e400 included, turned into an InputError "NAME:LINE:COLUMN: ...".
// No std::regex: its backtracking overflowed the stack on a 50 KB
// unterminated string in the parser's error message.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace glint {

nlohmann::json parse_guarded_json(std::string_view text, const std::string& name);

// The line and column (both from 1) of byte `offset` in `text`.
std::pair<size_t, size_t> line_and_column(std::string_view text, size_t offset);

}  // namespace glint
