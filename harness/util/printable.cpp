#include "util/printable.hpp"

#include <fmt/format.h>

#include "util/utf8.hpp"

namespace glint {

namespace {


bool control(char32_t cp) { return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F); }

// Calls out(kind, offset, length): kind 0 plain text, 1 a byte to escape.
template <class Out>
void scan(std::string_view s, bool keep_newlines, Out&& out) {
    for (size_t i = 0; i < s.size();) {
        char32_t cp = 0;
        const size_t n = utf8_sequence(s, i, cp);
        if (n == 0) {
            out(true, i, 1);
            ++i;
            continue;
        }
        const bool kept = keep_newlines && (cp == '\n' || cp == '\t');
        if (control(cp) && !kept) {
            for (size_t k = 0; k < n; ++k) out(true, i + k, 1);  // a C1 control: each of its bytes
        } else {
            out(false, i, n);
        }
        i += n;
    }
}

}  // namespace

std::string printable(std::string_view s, bool keep_newlines) {
    std::string out;
    out.reserve(s.size());
    scan(s, keep_newlines, [&](bool escape, size_t at, size_t n) {
        if (escape)
            out += fmt::format("\\x{:02x}", static_cast<unsigned char>(s[at]));
        else
            out.append(s.substr(at, n));
    });
    return out;
}

size_t printable_columns(std::string_view s, size_t bytes) {
    size_t columns = 0;
    scan(s.substr(0, std::min(bytes, s.size())), false,
         [&](bool escape, size_t, size_t) { columns += escape ? 4 : 1; });
    return columns;
}

size_t first_non_text_byte(std::string_view s) {
    // Bytes only: a Latin-1 or Windows-1252 comment is still a text file a
    // student wrote, and glslang takes it; a C0 control byte or DEL is not text.
    for (size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        const bool whitespace = c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
        if ((c < 0x20 && !whitespace) || c == 0x7F) return i;
    }
    return std::string_view::npos;
}

}  // namespace glint
