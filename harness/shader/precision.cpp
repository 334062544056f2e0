#include "shader/precision.hpp"

#include <cctype>
#include <functional>

namespace glint {
namespace {

bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Calls `on_word(begin, end)` for each identifier outside comments.
void for_each_word(const std::string& text, const std::function<void(size_t, size_t)>& on_word) {
    size_t i = 0;
    while (i < text.size()) {
        if (text.compare(i, 2, "//") == 0) {
            i = text.find('\n', i);
            if (i == std::string::npos) return;
            continue;
        }
        if (text.compare(i, 2, "/*") == 0) {
            i = text.find("*/", i + 2);
            if (i == std::string::npos) return;
            i += 2;
            continue;
        }
        if (identifier_char(text[i])) {
            size_t end = i;
            while (end < text.size() && identifier_char(text[end])) ++end;
            on_word(i, end);
            i = end;
            continue;
        }
        ++i;
    }
}

bool reduced(std::string_view word) { return word == "mediump" || word == "lowp"; }

}  // namespace

std::optional<PrecisionMode> parse_precision_mode(std::string_view name) {
    for (PrecisionMode m : {PrecisionMode::browser, PrecisionMode::as_written})
        if (precision_mode_name(m) == name) return m;
    return std::nullopt;
}

std::string_view precision_mode_name(PrecisionMode mode) {
    return mode == PrecisionMode::browser ? "browser" : "as-written";
}

bool asks_for_reduced_precision(const std::string& text) {
    bool found = false;
    for_each_word(text, [&](size_t b, size_t e) { found = found || reduced(std::string_view(text).substr(b, e - b)); });
    return found;
}

std::string promote_precision(const std::string& text) {
    std::string out;
    out.reserve(text.size() + 16);
    size_t copied = 0;
    for_each_word(text, [&](size_t b, size_t e) {
        if (!reduced(std::string_view(text).substr(b, e - b))) return;
        out.append(text, copied, b - copied);
        out += "highp";
        copied = e;
    });
    out.append(text, copied, std::string::npos);
    return out;
}

}  // namespace glint
