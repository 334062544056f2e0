#include "project/json_guard.hpp"

#include <fmt/format.h>

#include "util/error.hpp"
#include "util/input_limits.hpp"

namespace glint {
namespace {

using nlohmann::json;

// Brackets outside strings, deepest first reached: InputError past kMaxJsonDepth.
void check_depth(std::string_view text, const std::string& name) {
    int depth = 0;
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') in_string = true;
        else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) {
                const auto [line, column] = line_and_column(text, i);
                throw InputError(fmt::format("{}:{}:{}: JSON nested more than {} levels deep", name, line, column,
                                             kMaxJsonDepth));
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

// "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..." -> 3, 5, "syntax error ...".
bool read_number_after(std::string_view s, std::string_view key, size_t& value, size_t& end) {
    const size_t at = s.find(key);
    if (at == std::string_view::npos) return false;
    size_t i = at + key.size(), v = 0;
    const size_t first = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9' && v < (size_t(1) << 40)) v = v * 10 + size_t(s[i++] - '0');
    if (i == first) return false;
    value = v;
    end = i;
    return true;
}

// nlohmann quotes the last token it read, which can be the whole 50 KB of an unterminated string.
std::string shortened(std::string s) {
    constexpr size_t kMax = 200;
    if (s.size() > kMax) s = s.substr(0, kMax) + "...";
    return s;
}

std::string without_prefix(const std::string& what) {
    const size_t close = what.rfind("] ", 64);
    return what.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? what.substr(close + 2) : what;
}

}  // namespace

std::pair<size_t, size_t> line_and_column(std::string_view text, size_t offset) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

json parse_guarded_json(std::string_view text, const std::string& name) {
    if (text.size() > kMaxProjectBytes)
        throw InputError(fmt::format("{}: {} bytes of JSON; glint reads at most {} MiB", name, text.size(),
                                     kMaxProjectBytes / kMiB));
    check_depth(text, name);
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        const std::string what = e.what();
        size_t line = 0, column = 0, end = 0;
        if (read_number_after(what, "at line ", line, end) && read_number_after(what, ", column ", column, end)) {
            const size_t colon = what.find(": ", end);
            const std::string detail = colon == std::string::npos ? without_prefix(what) : what.substr(colon + 2);
            throw InputError(fmt::format("{}:{}:{}: malformed JSON: {}", name, line, column, shortened(detail)));
        }
        throw InputError(fmt::format("{}: malformed JSON at byte {}: {}", name, e.byte, shortened(without_prefix(what))));
    } catch (const json::exception& e) {
        // out_of_range.406 "number overflow parsing '1e400'": no position; find the token.
        const std::string what = e.what();
        const size_t q = what.find('\'');
        const size_t q2 = q == std::string::npos ? q : what.find('\'', q + 1);
        if (q2 != std::string::npos && q2 > q + 1) {
            const size_t at = text.find(std::string_view(what).substr(q + 1, q2 - q - 1));
            if (at != std::string_view::npos) {
                const auto [line, column] = line_and_column(text, at);
                throw InputError(fmt::format("{}:{}:{}: {}", name, line, column, shortened(without_prefix(what))));
            }
        }
        throw InputError(fmt::format("{}: {}", name, shortened(without_prefix(what))));
    }
}

}  // namespace glint
