#pragma once
// GLSL ES source as its preprocessor sees it, before any macro is expanded:
// lines end at LF, CRLF or a lone CR (GLSL ES 3.00 §3.1); backslash-newline
// continuations are spliced out before tokens are formed (§3.2), so
// `medi\<newline>ump` is one token and a `//` comment continues onto the next
// line; comments are whitespace; a '#' first on its line starts a directive
// that runs to the end of its (spliced) line. Every token keeps its span in the
// original text and the line glslang gives it, so an edit can be made to the
// student's bytes and a diagnostic mapped back to the student's line.
//
// Everything here is one forward pass with no recursion: a 4 MiB shader, or a
// 30,000-character directive, costs time in proportion to its length.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

// Where each line starts, as GLSL ES counts lines. Built once, so that
// quoting a line or numbering an offset is a lookup, not a re-read.
class LineIndex {
public:
    explicit LineIndex(std::string_view text);
    // Line terminators + 1: "a\nb" and "a\n" both have 2 lines (the second may be empty).
    int count() const { return int(starts_.size()); }
    int line_of(size_t offset) const;               // 1-based
    size_t start_of(int line) const { return starts_[size_t(line - 1)]; }
    std::string_view line(int number) const;        // without its terminator; empty when out of range

private:
    std::string_view text_;
    std::vector<size_t> starts_;
};

// Number of line terminators (LF, CRLF, lone CR) in text.
int count_line_ends(std::string_view text);
// Length of the line terminator at text[i] (0 when there is none).
size_t line_end_length(std::string_view text, size_t i);

enum class TokenKind { identifier, number, punctuator, other };

struct Token {
    TokenKind kind = TokenKind::other;
    std::string_view spelling;  // the token after continuations are spliced out
    size_t offset = 0;          // span in the original text, continuations inside it included
    size_t length = 0;
    int line = 0;               // of its first character, 1-based, as glslang numbers it
    int column = 0;             // byte on that physical line, 1-based
    bool spliced = false;       // its span contains a line continuation
    int directive = -1;         // index into TokenizedSource::directives, or -1

    size_t end() const { return offset + length; }
    bool is(std::string_view s) const { return spelling == s; }
};

struct Directive {
    std::string_view name;      // "version", "define", "line", ...; empty for a lone '#'
    size_t first_token = 0;     // tokens [first_token, end_token), '#' first
    size_t end_token = 0;
    size_t offset = 0;          // from the '#' to the end of its logical line, terminator excluded
    size_t end = 0;
    int line = 0;
};

// The whole text's tokens in order. Spellings point into `spliced`, which this
// object owns (copies share it), not into the text it was made from.
struct TokenizedSource {
    std::vector<Token> tokens;
    std::vector<Directive> directives;
    std::shared_ptr<std::string> spliced;  // the text with continuations removed (owns spellings)

    const Directive* directive_of(const Token& t) const {
        return t.directive < 0 ? nullptr : &directives[size_t(t.directive)];
    }
};

TokenizedSource tokenize_glsl(std::string_view text);

}  // namespace glint
