#pragma once
// Text from untrusted sources (file and folder names, shader bytes, batch
// lists) reaches terminals, CSV files and exception messages. A NUL cuts a
// C string (what() stops there, and the caret after it is lost); ESC and the
// other control bytes drive a terminal; invalid UTF-8 garbles a report. These
// helpers show such bytes as visible escapes instead, so that two different
// names stay different and nothing is dropped.
#include <cstddef>
#include <string>
#include <string_view>

namespace glint {

// Every control byte (C0, DEL, the C1 range U+0080..U+009F) and every byte
// that is not part of valid UTF-8 becomes \xNN; a backslash stays as it is.
// With keep_newlines, '\n' and '\t' pass (multi-line messages keep their form).
std::string printable(std::string_view s, bool keep_newlines = false);

// How many columns printable(s.substr(0, bytes)) takes on a terminal: an
// escape is four, a UTF-8 sequence one. For carets under escaped text.
size_t printable_columns(std::string_view s, size_t bytes);

// Where `s` stops being text a person wrote: the offset of its first NUL, DEL
// or control byte other than \t \n \v \f \r; npos when none. (Not UTF-8
// validity: a Latin-1 comment is still a text file.)
size_t first_non_text_byte(std::string_view s);

}  // namespace glint
