#include "shader/source_rewriter.hpp"

#include <algorithm>
#include <stdexcept>

namespace glint {
namespace {

bool has_line_end(std::string_view s) { return s.find_first_of("\r\n") != std::string_view::npos; }

// Appends `piece` where it did not follow `out` in the original: a lone CR
// and an LF that come together would end one line where there were two (and
// Mesa reads LF CR as one line end too), so a space keeps them apart.
void append_apart(std::string& out, std::string_view piece) {
    if (!out.empty() && !piece.empty() &&
        ((out.back() == '\r' && piece.front() == '\n') || (out.back() == '\n' && piece.front() == '\r')))
        out += ' ';
    out.append(piece);
}

// What must stay of a span so that it still ends the same lines: its line
// ends, with the continuations' backslashes when `splices` (a replaced token
// glued to what follows it), else without them (an erased span).
std::string line_ends_of(std::string_view span, bool splices) {
    std::string out;
    size_t last_end = std::string_view::npos;  // where the previous kept line end stopped
    for (size_t i = 0; i < span.size();) {
        const size_t e = line_end_length(span, i);
        if (!e) {
            ++i;
            continue;
        }
        std::string piece = splices ? "\\" : "";
        piece.append(span.substr(i, e));
        if (i == last_end) out += piece;
        else append_apart(out, piece);
        i += e;
        last_end = i;
    }
    return out;
}

bool ends_with_backslash(std::string_view s) { return !s.empty() && s.back() == '\\'; }

}  // namespace

void SourceRewriter::add(size_t offset, size_t end, std::string text, bool keep_line_ends) {
    if (offset > end || end > text_.size()) throw std::invalid_argument("a source edit outside the text");
    edits_.push_back({offset, end, std::move(text), keep_line_ends, edits_.size()});
}

void SourceRewriter::replace(const Token& token, std::string_view with) {
    if (has_line_end(with)) throw std::invalid_argument("a source edit may not add a line end");
    if (ends_with_backslash(with)) throw std::invalid_argument("a source edit may not end with a backslash");
    // A token split by continuations is replaced whole; its continuations
    // follow the new text, so it stays glued to what came after it and on
    // the line it started on.
    std::string text(with);
    if (token.spliced) text += line_ends_of(text_.substr(token.offset, token.length), true);
    add(token.offset, token.end(), std::move(text), false);
}

void SourceRewriter::insert(size_t offset, std::string_view text) {
    if (has_line_end(text)) throw std::invalid_argument("a source edit may not add a line end");
    // (It could splice the line it stands on with the next.)
    if (ends_with_backslash(text)) throw std::invalid_argument("a source edit may not end with a backslash");
    add(offset, offset, std::string(text), false);
}

void SourceRewriter::insert_before(const Token& token, std::string_view text) { insert(token.offset, text); }

void SourceRewriter::insert_after(const Token& token, std::string_view text) { insert(token.end(), text); }

void SourceRewriter::wrap(const Token& first, const Token& last, std::string_view before, std::string_view after) {
    if (last.offset < first.offset) throw std::invalid_argument("wrap: the last token comes before the first");
    insert_before(first, before);
    insert_after(last, after);
}

void SourceRewriter::erase(size_t offset, size_t end) { add(offset, end, {}, true); }

std::string SourceRewriter::result() const {
    std::vector<const Edit*> order;
    order.reserve(edits_.size());
    for (const Edit& e : edits_) order.push_back(&e);
    // By place; at one place insertions before a replacement that starts there.
    std::sort(order.begin(), order.end(), [](const Edit* a, const Edit* b) {
        if (a->offset != b->offset) return a->offset < b->offset;
        const bool a_insert = a->offset == a->end, b_insert = b->offset == b->end;
        if (a_insert != b_insert) return a_insert;
        return a->order < b->order;
    });
    std::string out;
    out.reserve(text_.size() + 16 * edits_.size());
    size_t copied = 0;
    for (const Edit* e : order) {
        if (e->offset < copied) throw std::invalid_argument("source edits overlap");
        append_apart(out, text_.substr(copied, e->offset - copied));
        append_apart(out, e->text);
        if (e->keep_line_ends) append_apart(out, line_ends_of(text_.substr(e->offset, e->end - e->offset), false));
        copied = e->end;
    }
    append_apart(out, text_.substr(copied));
    return out;
}

}  // namespace glint
