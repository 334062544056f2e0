#pragma once
// Token-level edits of a student's shader that keep every line on its number:
// the one way glint changes a source before a compiler sees it (precision
// promotion, the three.js convention; later zero-initialisation,
// instrumentation, repairs). Edits name tokens from tokenize_glsl of the same
// text; the result is built in one pass. No edit adds or removes a line end:
// inserted text may not contain one (std::invalid_argument), a replaced token
// keeps the continuations inside its span, and an erased span keeps its line
// ends. Diagnostics on the result therefore point at the student's lines, less
// whatever prelude is put in front.
//
//     const TokenizedSource src = tokenize_glsl(text);
//     SourceRewriter edit(text);
//     for (const Token& t : src.tokens) if (t.is("mediump")) edit.replace(t, "highp");
//     std::string out = edit.result();
#include <string>
#include <string_view>
#include <vector>

#include "shader/glsl_tokens.hpp"

namespace glint {

class SourceRewriter {
public:
    explicit SourceRewriter(std::string_view text) : text_(text) {}

    void replace(const Token& token, std::string_view with);
    void insert_before(const Token& token, std::string_view text);
    void insert_after(const Token& token, std::string_view text);
    // `before` ahead of `first`, `after` behind `last` (first..last in order).
    void wrap(const Token& first, const Token& last, std::string_view before, std::string_view after);
    // Removes [offset, end) except its line ends (the backslash of a
    // continuation goes with it, so what followed starts a line of its own).
    void erase(size_t offset, size_t end);

    bool empty() const { return edits_.empty(); }
    // Replaced spans must not overlap (std::invalid_argument); insertions at one
    // place come out in the order they were made.
    std::string result() const;

private:
    struct Edit {
        size_t offset, end;  // the span replaced; offset == end for an insertion
        std::string text;
        bool keep_line_ends;  // erase: the span's line ends stay
        size_t order;
    };
    void add(size_t offset, size_t end, std::string text, bool keep_line_ends);
    void insert(size_t offset, std::string_view text);

    std::string_view text_;
    std::vector<Edit> edits_;
};

}  // namespace glint
