#include "shader/glsl_tokens.hpp"

#include <algorithm>
#include <array>

namespace glint {

size_t line_end_length(std::string_view text, size_t i) {
    if (i >= text.size()) return 0;
    if (text[i] == '\n') return 1;
    if (text[i] == '\r') return i + 1 < text.size() && text[i + 1] == '\n' ? 2 : 1;
    return 0;
}

int count_line_ends(std::string_view text) {
    int n = 0;
    for (size_t i = 0; i < text.size();) {
        const size_t e = line_end_length(text, i);
        if (e) {
            ++n;
            i += e;
        } else {
            ++i;
        }
    }
    return n;
}

LineIndex::LineIndex(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (size_t i = 0; i < text.size();) {
        const size_t e = line_end_length(text, i);
        if (e) {
            i += e;
            starts_.push_back(i);
        } else {
            ++i;
        }
    }
}

int LineIndex::line_of(size_t offset) const {
    return int(std::upper_bound(starts_.begin(), starts_.end(), offset) - starts_.begin());
}

std::string_view LineIndex::line(int number) const {
    if (number < 1 || number > count()) return {};
    const size_t b = starts_[size_t(number - 1)];
    size_t e = b;
    while (e < text_.size() && !line_end_length(text_, e)) ++e;
    return text_.substr(b, e - b);
}

namespace {

// The text with every backslash-newline removed, and where each removal was:
// logical index i is original offset i + removed(i).
struct Spliced {
    std::string text;
    struct Cut {
        size_t logical;  // first logical index after the cut
        size_t removed;  // characters removed up to and including this cut
    };
    std::vector<Cut> cuts;
};

Spliced splice(std::string_view in) {
    Spliced s;
    s.text.reserve(in.size());
    size_t removed = 0;
    for (size_t i = 0; i < in.size(); ++i) {
        if (in[i] == '\\') {
            if (const size_t e = line_end_length(in, i + 1)) {
                removed += 1 + e;
                s.cuts.push_back({s.text.size(), removed});
                i += e;
                continue;
            }
        }
        s.text.push_back(in[i]);
    }
    return s;
}

// Maps logical indices to original offsets, for indices that only grow.
class OffsetMap {
public:
    explicit OffsetMap(const std::vector<Spliced::Cut>& cuts) : cuts_(cuts) {}
    // The original offset of logical character i (cuts at i come before it).
    size_t original(size_t i) {
        while (next_ < cuts_.size() && cuts_[next_].logical <= i) removed_ = cuts_[next_++].removed;
        return i + removed_;
    }

private:
    const std::vector<Spliced::Cut>& cuts_;
    size_t next_ = 0;
    size_t removed_ = 0;
};

bool ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool ident_char(char c) { return ident_start(c) || digit(c); }
bool hex_digit(char c) { return digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// A number as glslang scans one: decimal, octal or hex integers with an
// optional u, floats with a fraction and/or exponent and an optional f or lf.
size_t number_length(std::string_view s, size_t i) {
    const size_t b = i;
    if (s[i] == '0' && i + 2 < s.size() && (s[i + 1] == 'x' || s[i + 1] == 'X') && hex_digit(s[i + 2])) {
        i += 2;
        while (i < s.size() && hex_digit(s[i])) ++i;
        if (i < s.size() && (s[i] == 'u' || s[i] == 'U')) ++i;
        return i - b;
    }
    bool is_float = false;
    while (i < s.size() && digit(s[i])) ++i;
    if (i < s.size() && s[i] == '.') {
        is_float = true;
        ++i;
        while (i < s.size() && digit(s[i])) ++i;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        size_t j = i + 1;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        if (j < s.size() && digit(s[j])) {
            is_float = true;
            i = j;
            while (i < s.size() && digit(s[i])) ++i;
        }
    }
    if (i < s.size()) {
        if (!is_float && (s[i] == 'u' || s[i] == 'U')) ++i;
        else if (is_float && (s[i] == 'f' || s[i] == 'F')) ++i;
        else if (is_float && i + 1 < s.size() && ((s[i] == 'l' && s[i + 1] == 'f') || (s[i] == 'L' && s[i + 1] == 'F'))) i += 2;
    }
    return i - b;
}

size_t punctuator_length(std::string_view s, size_t i) {
    static constexpr std::array<std::string_view, 2> three = {"<<=", ">>="};
    static constexpr std::array<std::string_view, 20> two = {"++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||",
                                                             "^^", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "##"};
    for (auto p : three)
        if (s.compare(i, 3, p) == 0) return 3;
    for (auto p : two)
        if (s.compare(i, 2, p) == 0) return 2;
    return 1;
}

bool is_punctuator(char c) {
    return std::string_view("{}[]().,;:+-*/%<>=!~&|^?#").find(c) != std::string_view::npos;
}

}  // namespace

TokenizedSource tokenize_glsl(std::string_view original) {
    TokenizedSource out;
    auto spliced = splice(original);
    out.spliced = std::make_shared<std::string>(std::move(spliced.text));
    const std::string_view s = *out.spliced;
    OffsetMap map(spliced.cuts);
    const LineIndex lines(original);

    bool line_start = true;  // no token yet on this logical line
    int open = -1;           // the directive being read
    auto close_directive = [&](size_t logical_end) {
        if (open < 0) return;
        Directive& d = out.directives[size_t(open)];
        d.end_token = out.tokens.size();
        d.end = logical_end >= s.size() ? original.size() : map.original(logical_end);
        open = -1;
    };
    size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (const size_t e = line_end_length(s, i)) {
            close_directive(i);
            line_start = true;
            i += e;
            continue;
        }
        if (blank(c)) {
            ++i;
            continue;
        }
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
            while (i < s.size() && s[i] != '\n' && s[i] != '\r') ++i;
            continue;
        }
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
            const size_t close = s.find("*/", i + 2);
            i = close == std::string_view::npos ? s.size() : close + 2;
            continue;
        }
        Token t;
        size_t n = 1;
        if (ident_start(c)) {
            t.kind = TokenKind::identifier;
            while (i + n < s.size() && ident_char(s[i + n])) ++n;
        } else if (digit(c) || (c == '.' && i + 1 < s.size() && digit(s[i + 1]))) {
            t.kind = TokenKind::number;
            n = number_length(s, i);
        } else if (is_punctuator(c)) {
            t.kind = TokenKind::punctuator;
            n = punctuator_length(s, i);
        }
        t.spelling = s.substr(i, n);
        t.offset = map.original(i);
        t.length = map.original(i + n - 1) + 1 - t.offset;
        t.spliced = t.length != n;
        t.line = lines.line_of(t.offset);
        t.column = int(t.offset - lines.start_of(t.line)) + 1;
        if (c == '#' && n == 1 && line_start && open < 0) {
            open = int(out.directives.size());
            Directive d;
            d.first_token = out.tokens.size();
            d.offset = t.offset;
            d.line = t.line;
            out.directives.push_back(d);
        } else if (open >= 0 && out.tokens.size() == out.directives[size_t(open)].first_token + 1 &&
                   t.kind == TokenKind::identifier) {
            out.directives[size_t(open)].name = t.spelling;
        }
        t.directive = open;
        out.tokens.push_back(t);
        line_start = false;
        i += n;
    }
    close_directive(s.size());
    return out;
}

}  // namespace glint
