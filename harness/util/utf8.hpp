#pragma once
// UTF-8 as students' text arrives: every place that shows such text (escaping
// for a terminal, for HTML and XML) reads it one sequence at a time with this.
#include <cstddef>
#include <string_view>

namespace glint {

// Length of the valid UTF-8 sequence at s[i] and its code point; 0 when invalid
// (overlong forms and surrogates included, so nothing is smuggled past).
size_t utf8_sequence(std::string_view s, size_t i, char32_t& cp);

}  // namespace glint
