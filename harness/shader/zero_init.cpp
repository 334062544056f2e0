#include "shader/zero_init.hpp"

#include <algorithm>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "shader/glsl_tokens.hpp"
#include "shader/source_rewriter.hpp"

namespace glint {
namespace {

bool is_basic_type(std::string_view s) {
    static const std::set<std::string_view> types = {
        "float", "int",   "uint",   "bool",   "vec2",   "vec3",   "vec4",   "ivec2",  "ivec3",  "ivec4",
        "uvec2", "uvec3", "uvec4",  "bvec2",  "bvec3",  "bvec4",  "mat2",   "mat3",   "mat4",   "mat2x2",
        "mat2x3", "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4"};
    return types.count(s) > 0;
}

bool is_qualifier(std::string_view s) {
    static const std::set<std::string_view> q = {"const",  "in",     "out",       "inout",    "uniform",
                                                 "attribute", "varying", "flat",  "smooth",   "centroid",
                                                 "invariant", "highp", "mediump", "lowp",     "precise",
                                                 "noperspective", "buffer", "shared"};
    return q.count(s) > 0;
}

bool is_compound_assignment(std::string_view s) {
    return s == "+=" || s == "-=" || s == "*=" || s == "/=" || s == "%=" || s == "<<=" || s == ">>=" ||
           s == "&=" || s == "|=" || s == "^=";
}

// The shader's tokens outside directives, with the brace structure: which
// brace opens a function body or a block inside one (code), and which a
// struct, an interface block or an initialiser list (not code).
struct Structure {
    std::shared_ptr<std::string> spliced;  // owns the tokens' spellings
    std::vector<Token> toks;
    std::vector<int> depth;         // brace depth before the token
    std::vector<int> function;      // index into bodies of the body the token is in, or -1
    std::vector<bool> in_code;      // innermost brace is a code block
    struct Body {
        std::string name;
        size_t open = 0, close = 0;  // token indices of its braces
    };
    std::vector<Body> bodies;
    std::set<std::string> functions;      // user-defined function names
    std::set<std::string> in_directives;  // identifiers a directive mentions (a macro may touch them)
};

Structure structure_of(const std::string& text) {
    const TokenizedSource src = tokenize_glsl(text);
    Structure s;
    s.spliced = src.spliced;
    for (const Token& t : src.tokens) {
        if (t.directive >= 0) {
            if (t.kind == TokenKind::identifier) s.in_directives.insert(std::string(t.spelling));
            continue;
        }
        s.toks.push_back(t);
    }
    std::vector<bool> code_stack;  // per open brace: is it code
    int current_body = -1;
    for (size_t i = 0; i < s.toks.size(); ++i) {
        const Token& t = s.toks[i];
        s.depth.push_back(int(code_stack.size()));
        s.function.push_back(current_body);
        s.in_code.push_back(!code_stack.empty() && code_stack.back());
        if (t.is("{")) {
            const Token* prev = i > 0 ? &s.toks[i - 1] : nullptr;
            bool code = false;
            if (code_stack.empty()) {
                // A function body: `) {` at file scope. Its name is the identifier before the matching `(`.
                if (prev && prev->is(")")) {
                    int level = 0;
                    size_t j = i - 1;
                    for (;; --j) {
                        if (s.toks[j].is(")")) ++level;
                        if (s.toks[j].is("(") && --level == 0) break;
                        if (j == 0) break;
                    }
                    if (j > 0 && s.toks[j - 1].kind == TokenKind::identifier) {
                        code = true;
                        current_body = int(s.bodies.size());
                        s.bodies.push_back({std::string(s.toks[j - 1].spelling), i, 0});
                        s.functions.insert(std::string(s.toks[j - 1].spelling));
                        s.function.back() = current_body;
                    }
                }
            } else if (code_stack.back()) {
                code = prev && (prev->is(")") || prev->is(";") || prev->is("{") || prev->is("}") || prev->is("else") ||
                                prev->is("do") || prev->is(":"));
            }
            code_stack.push_back(code);
        } else if (t.is("}")) {
            if (!code_stack.empty()) code_stack.pop_back();
            if (code_stack.empty() && current_body >= 0) {
                s.bodies[size_t(current_body)].close = i;
                current_body = -1;
            }
        }
    }
    return s;
}

struct Declared {
    ZeroInitCandidate candidate;
    size_t name_token = 0;
    size_t scope_end = 0;  // a local: the token that closes its block
    int scope_depth = 0;
};

bool statement_start(const Structure& s, size_t i) {
    if (i == 0) return true;
    const Token& p = s.toks[i - 1];
    return p.is(";") || p.is("{") || p.is("}");
}

// Declarations without an initialiser at statement starts: globals and
// outputs at file scope, locals in code blocks.
std::vector<Declared> declarations(const Structure& s, Stage stage, bool es100) {
    std::vector<Declared> out;
    const size_t n = s.toks.size();
    for (size_t i = 0; i < n; ++i) {
        if (!statement_start(s, i)) continue;
        const bool file_scope = s.depth[i] == 0;
        if (!file_scope && !s.in_code[i]) continue;  // a struct's or block's members
        size_t j = i;
        bool output = false, other_storage = false;
        if (j < n && s.toks[j].is("layout") && j + 1 < n && s.toks[j + 1].is("(")) {
            while (j < n && !s.toks[j].is(")")) ++j;
            ++j;
        }
        while (j < n && is_qualifier(s.toks[j].spelling)) {
            const auto q = s.toks[j].spelling;
            if (q == "out" || (q == "varying" && stage == Stage::vertex && es100)) output = true;
            else if (q != "highp" && q != "mediump" && q != "lowp" && q != "invariant" && q != "precise" &&
                     q != "flat" && q != "smooth" && q != "centroid" && q != "noperspective")
                other_storage = true;
            ++j;
        }
        if (other_storage || j >= n || !is_basic_type(s.toks[j].spelling)) continue;
        if (!file_scope && output) continue;
        const Token& type = s.toks[j];
        ++j;
        if (j >= n || s.toks[j].is("[")) continue;  // an array type
        // Declarators: NAME [= init] {, NAME [= init]} ;
        std::vector<Declared> here;
        bool ok = true;
        while (j < n) {
            if (s.toks[j].kind != TokenKind::identifier) { ok = false; break; }
            const size_t name = j++;
            if (j < n && (s.toks[j].is("(") || s.toks[j].is("{"))) { ok = false; break; }  // a function, a block
            const bool array = j < n && s.toks[j].is("[");
            if (array)
                while (j < n && !s.toks[j].is("]")) ++j;
            if (array) ++j;
            bool initialised = false;
            if (j < n && s.toks[j].is("=")) {
                initialised = true;
                int level = 0;
                for (++j; j < n; ++j) {
                    if (s.toks[j].is("(") || s.toks[j].is("[") || s.toks[j].is("{")) ++level;
                    if (s.toks[j].is(")") || s.toks[j].is("]") || s.toks[j].is("}")) --level;
                    if (level == 0 && (s.toks[j].is(",") || s.toks[j].is(";"))) break;
                }
            }
            if (!initialised && !array) {
                Declared d;
                d.candidate.name = std::string(s.toks[name].spelling);
                d.candidate.type = std::string(type.spelling);
                d.candidate.kind = output ? ZeroInitKind::output : file_scope ? ZeroInitKind::global : ZeroInitKind::local;
                d.candidate.declared_line = s.toks[name].line;
                d.name_token = name;
                d.scope_depth = s.depth[i];
                here.push_back(d);
            }
            if (j < n && s.toks[j].is(",")) { ++j; continue; }
            if (j < n && s.toks[j].is(";")) break;
            ok = false;
            break;
        }
        if (!ok) continue;
        for (auto& d : here) {
            if (d.candidate.kind == ZeroInitKind::local) {
                size_t k = d.name_token;
                while (k < n && s.depth[k] >= d.scope_depth) ++k;
                d.scope_end = k == 0 ? 0 : k - 1;  // the `}` closing its block (its depth is still the block's)
            }
            out.push_back(std::move(d));
        }
    }
    return out;
}

// An occurrence of the variable (not a member name after '.').
bool occurrence(const Structure& s, size_t k, const std::string& name) {
    return s.toks[k].kind == TokenKind::identifier && s.toks[k].spelling == name && !(k > 0 && s.toks[k - 1].is("."));
}

// The callee of the call whose argument list the token at k is directly in, or "".
std::string callee_of(const Structure& s, size_t k) {
    int level = 0;
    for (size_t j = k; j-- > 0;) {
        if (s.toks[j].is(")")) ++level;
        else if (s.toks[j].is("(")) {
            if (level == 0) return j > 0 && s.toks[j - 1].kind == TokenKind::identifier ? std::string(s.toks[j - 1].spelling) : "";
            --level;
        } else if (level == 0 && (s.toks[j].is(";") || s.toks[j].is("{") || s.toks[j].is("}"))) {
            return "";
        }
    }
    return "";
}

enum class Use { definite_write, conditional_write, read, unsure };

// What the occurrence at k does; `next` is where scanning resumes.
Use classify(const Structure& s, size_t k, const std::string& name, int base_depth, size_t& next) {
    const size_t n = s.toks.size();
    next = k + 1;
    const Token* after = k + 1 < n ? &s.toks[k + 1] : nullptr;
    const Token* before = k > 0 ? &s.toks[k - 1] : nullptr;
    if (before && is_basic_type(before->spelling)) return Use::unsure;  // redeclared (shadowed)
    if ((after && (after->is("++") || after->is("--"))) || (before && (before->is("++") || before->is("--"))))
        return Use::read;
    if (after && is_compound_assignment(after->spelling)) return Use::read;
    if (after && (after->is(".") || after->is("["))) return Use::unsure;  // a part of it: read or written
    if (after && after->is("=")) {
        // The right-hand side is evaluated before the store: reading the name there reads it first.
        size_t j = k + 2;
        int level = 0;
        bool reads_itself = false;
        for (; j < n; ++j) {
            if (s.toks[j].is("(")) ++level;
            if (s.toks[j].is(")")) {
                if (level == 0) break;
                --level;
            }
            if (level == 0 && (s.toks[j].is(";") || s.toks[j].is(","))) break;
            if (occurrence(s, j, name)) reads_itself = true;
        }
        next = j;
        if (reads_itself) return Use::read;
        const bool plain_statement = statement_start(s, k) && s.depth[k] == base_depth;
        return plain_statement ? Use::definite_write : Use::conditional_write;
    }
    if (before && (before->is("(") || before->is(",")) && after && (after->is(",") || after->is(")"))) {
        const std::string callee = callee_of(s, k);
        // A user function's (or modf's) out parameter may be what writes it.
        if (callee.empty() || s.functions.count(callee) || callee == "modf") return Use::unsure;
    }
    return Use::read;
}

void analyse(const Structure& s, Declared& d) {
    const std::string& name = d.candidate.name;
    if (s.in_directives.count(name)) return;  // a macro may read or write it
    size_t from = d.name_token + 1, to = d.scope_end;
    int base_depth = d.scope_depth;
    if (d.candidate.kind != ZeroInitKind::local) {
        // Used in any function other than main: the order of calls decides; say nothing.
        const Structure::Body* main = nullptr;
        for (const auto& b : s.bodies) {
            if (b.name == "main") {
                main = &b;
                continue;
            }
            for (size_t k = b.open; k <= b.close && k < s.toks.size(); ++k)
                if (occurrence(s, k, name)) return;
        }
        if (!main || main->close == 0) return;
        from = main->open + 1;
        to = main->close;
        base_depth = 1;
    }
    bool conditionally_written = false;
    bool seen = false;
    for (size_t k = from; k < to && k < s.toks.size();) {
        if (!occurrence(s, k, name)) {
            ++k;
            continue;
        }
        seen = true;
        size_t next = k + 1;
        const Use use = classify(s, k, name, base_depth, next);
        if (use == Use::unsure || use == Use::definite_write) return;
        if (use == Use::conditional_write) {
            conditionally_written = true;
        } else {  // read
            if (conditionally_written) return;
            d.candidate.read_before_written = true;
            d.candidate.read_line = s.toks[k].line;
            return;
        }
        k = std::max(next, k + 1);
    }
    if (!seen && d.candidate.kind == ZeroInitKind::output) d.candidate.never_written = true;
}

bool is_es100(const std::string& text) { return detect_version(text).number == 100; }

}  // namespace

std::optional<ZeroInitMode> parse_zero_init_mode(std::string_view name) {
    for (ZeroInitMode m : {ZeroInitMode::browser, ZeroInitMode::as_written})
        if (zero_init_mode_name(m) == name) return m;
    return std::nullopt;
}

std::string_view zero_init_mode_name(ZeroInitMode mode) { return mode == ZeroInitMode::browser ? "browser" : "as-written"; }

std::vector<ZeroInitCandidate> zero_init_candidates(const std::string& text, Stage stage) {
    const Structure s = structure_of(text);
    std::vector<Declared> found = declarations(s, stage, is_es100(text));
    std::vector<ZeroInitCandidate> out;
    for (auto& d : found) {
        analyse(s, d);
        out.push_back(d.candidate);
    }
    return out;
}

std::string zero_initialise(const std::string& text, Stage stage) {
    const Structure s = structure_of(text);
    const std::vector<Declared> found = declarations(s, stage, is_es100(text));
    if (found.empty()) return text;
    SourceRewriter edit(text);
    std::string outputs;
    for (const auto& d : found) {
        const std::string zero = d.candidate.type + "(0)";
        if (d.candidate.kind == ZeroInitKind::output)
            outputs += " " + d.candidate.name + " = " + zero + ";";
        else
            edit.insert_after(s.toks[d.name_token], " = " + zero);
    }
    if (!outputs.empty())
        for (const auto& b : s.bodies)
            if (b.name == "main") edit.insert_after(s.toks[b.open], outputs);
    return edit.empty() ? text : edit.result();
}

std::vector<std::string> zero_init_warnings(const ShaderFile& file, Stage stage) {
    std::vector<std::string> out;
    for (const auto& c : zero_init_candidates(file.text, stage)) {
        if (c.read_before_written && c.read_line > file.prelude_lines)
            out.push_back(fmt::format("`{}` is read before it is written ({}:{}): browsers start it at 0, other GPUs "
                                      "may not — initialise it",
                                      c.name, file.name, c.read_line - file.prelude_lines));
        else if (c.never_written && c.declared_line > file.prelude_lines)
            out.push_back(fmt::format("`{}` is never written ({}:{}): browsers give it 0, other GPUs may not — "
                                      "write it",
                                      c.name, file.name, c.declared_line - file.prelude_lines));
    }
    return out;
}

}  // namespace glint
