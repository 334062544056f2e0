#pragma once
// The repair search's candidate edits (issue 20): small changes to the
// student's own tokens, each one of the RepairEdit kinds at one place in the
// source. Tokens come from tokenize_glsl over the text the preprocessor sees;
// no edit touches a directive, a comment (comments are not tokens) or a token
// inside a conditional (#if/#ifdef/#ifndef ... #endif) region, which may be
// disabled. Every edit is applied with SourceRewriter, so no line moves.
#include <string>
#include <vector>

#include "shader/glslang_validator.hpp"
#include "shader/repair_edit.hpp"
#include "shader/shader_source.hpp"

namespace glint {

// One change of a token span [first, last] of one stage's token list: the
// tokens replaced by `with` (replace), or `before` and `after` put around them.
struct TokenOp {
    size_t first = 0, last = 0;
    bool replace = false;
    std::string with, before, after;
};

struct CandidateEdit {
    RepairEdit kind = RepairEdit::normalize_read;
    Stage stage = Stage::fragment;
    std::vector<TokenOp> ops;  // of one stage, not overlapping
};

// Every candidate for the pair, in source order per kind. `reflection`: the
// active uniforms and their types (glslang's reflection of the student's pair).
std::vector<CandidateEdit> repair_candidates(const ShaderPair& student, const Reflection& reflection);

// The pair with `edits` made (they may be of both stages); throws
// std::invalid_argument where two of them overlap.
ShaderPair apply_edits(const ShaderPair& student, const std::vector<const CandidateEdit*>& edits);

// Where an edit is, as the student sees it: the line of its first token, the
// line before and after (trimmed), the column. `repaired`: the same stage's text after the edits.
struct EditPlace {
    int line = 0, column = 0;
    std::string before, after;
};
EditPlace place_of(const CandidateEdit& e, const ShaderPair& student, const ShaderPair& repaired);
// Every line the edit changes, in the order of its ops: an edit of several ops
// (a light vector's two branches on two lines, a uniform declared where the
// stage lacked it) shows each line it changes, once.
std::vector<EditPlace> places_of(const CandidateEdit& e, const ShaderPair& student, const ShaderPair& repaired);

}  // namespace glint
