#include "shader/declared_uniforms.hpp"

#include "shader/glsl_tokens.hpp"

namespace glint {

std::vector<std::string> declared_uniform_names(std::string_view text) {
    const TokenizedSource src = tokenize_glsl(text);
    std::vector<const Token*> code;  // directives are not declarations
    for (const Token& t : src.tokens)
        if (t.directive < 0) code.push_back(&t);
    std::vector<std::string> names;
    int depth = 0;  // braces: only file-scope declarations are uniforms
    for (size_t i = 0; i < code.size(); ++i) {
        const Token& t = *code[i];
        if (t.is("{")) ++depth;
        if (t.is("}") && depth > 0) --depth;
        if (depth != 0 || t.kind != TokenKind::identifier || !t.is("uniform")) continue;
        // One declaration, to its ';'. An inline struct's body is skipped; a
        // '{' straight after the block name makes it a uniform block.
        int inner = 0, brackets = 0;
        size_t j = i + 1;
        bool block = j + 1 < code.size() && code[j]->kind == TokenKind::identifier && code[j + 1]->is("{");
        for (; j < code.size(); ++j) {
            const Token& u = *code[j];
            if (u.is("{")) ++inner;
            if (u.is("}")) --inner;
            if (u.is("[")) ++brackets;
            if (u.is("]")) --brackets;
            if (inner == 0 && u.is(";")) break;
            if (block || inner != 0 || brackets != 0 || u.kind != TokenKind::identifier || j + 1 >= code.size())
                continue;
            const Token& next = *code[j + 1];
            if (next.is(";") || next.is(",") || next.is("[") || next.is("=")) names.emplace_back(u.spelling);
        }
        i = j;
    }
    return names;
}

}  // namespace glint
