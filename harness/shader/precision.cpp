#include "shader/precision.hpp"

#include <algorithm>

#include "shader/glsl_tokens.hpp"
#include "shader/source_rewriter.hpp"

namespace glint {
namespace {

// The words the preprocessor sees (comments, continuations and CR-only line
// ends as GLSL ES reads them), directives included: `#define P mediump`
// lowers the precision of whatever P is written before.
bool reduced(const Token& t) { return t.kind == TokenKind::identifier && (t.is("mediump") || t.is("lowp")); }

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
    const TokenizedSource src = tokenize_glsl(text);
    return std::any_of(src.tokens.begin(), src.tokens.end(), reduced);
}

std::string promote_precision(const std::string& text) {
    const TokenizedSource src = tokenize_glsl(text);
    SourceRewriter edit(text);
    for (const Token& t : src.tokens)
        if (reduced(t)) edit.replace(t, "highp");
    return edit.empty() ? text : edit.result();
}

}  // namespace glint
