#include "shader/sanitizer.hpp"

#include <array>
#include <utility>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "shader/glsl_tokens.hpp"
#include "shader/source_rewriter.hpp"

namespace glint {
namespace {

struct Wrapped {
    std::string_view function;
    SanitizerOp op;
};
constexpr std::array<Wrapped, 6> kWrapped = {{{"pow", SanitizerOp::pow_undefined},
                                              {"normalize", SanitizerOp::normalize_zero},
                                              {"inversesqrt", SanitizerOp::inversesqrt_domain},
                                              {"sqrt", SanitizerOp::sqrt_negative},
                                              {"log", SanitizerOp::log_domain},
                                              {"log2", SanitizerOp::log_domain}}};

const Wrapped* wrapped(std::string_view name) {
    for (const auto& w : kWrapped)
        if (w.function == name) return &w;
    return nullptr;
}

bool is_float_type(std::string_view s) { return s == "float" || s == "vec2" || s == "vec3" || s == "vec4"; }

// The condition under which the call is undefined, for one component `c` (and `e`, pow's exponent).
std::string domain_error(std::string_view function, const std::string& c, const std::string& e) {
    if (function == "pow") return fmt::format("{0} < 0.0 || ({0} == 0.0 && {1} <= 0.0)", c, e);
    if (function == "sqrt") return c + " < 0.0";
    return c + " <= 0.0";  // inversesqrt, log, log2
}

// Two results an implementation might give instead, for `glint_resolve` 1 and 2
// (type t): what the common ways of evaluating the function give outside its
// domain, so that a shader relying on a result every implementation agrees on
// (log2(0) as a huge negative number, whatever its exact value) is not blamed.
std::pair<std::string, std::string> alternatives(std::string_view function, const std::string& t) {
    if (function == "pow")  // |x|^y (x = 0, y <= 0: 1), or 0 (NaN, clamped by what follows)
        return {t == "float" ? std::string("(x == 0.0 ? 1.0 : pow(abs(x), y))")
                             : fmt::format("mix(pow(abs(x), y), {0}(1.0), equal(x, {0}(0.0)))", t),
                t + "(0.0)"};
    if (function == "sqrt") return {"sqrt(abs(x))", t + "(0.0)"};
    if (function == "inversesqrt") return {fmt::format("inversesqrt(max(abs(x), {}(1e-30)))", t), t + "(0.0)"};
    if (function == "log" || function == "log2")  // a finite, very negative logarithm of |x|, or about -Inf
        return {fmt::format("{}(max(abs(x), {}(1e-30)))", function, t), t + "(-1e30)"};
    return {t + "(0.0)", t + "(1.0)"};  // normalize: the zero vector, or a vector of ones
}

// glint_divisor: per float genType, sets bit b when a component of the divisor
// is 0 and returns it; resolved, the zero components become 1e-30 (quotient
// huge, the dividend's sign) or 1e30 (quotient about 0). Int, uint and matrix
// divisors pass through unflagged, so that any divisor type still compiles.
std::string divisor_helpers() {
    std::string out;
    for (int n = 1; n <= 4; ++n) {
        const std::string t = n == 1 ? "float" : fmt::format("vec{}", n);
        const std::string zero = n == 1 ? "x == 0.0" : fmt::format("any(equal(x, {}(0.0)))", t);
        const std::string r1 = n == 1 ? "1e-30" : fmt::format("mix(x, {0}(1e-30), equal(x, {0}(0.0)))", t);
        const std::string r2 = n == 1 ? "1e30" : fmt::format("mix(x, {0}(1e30), equal(x, {0}(0.0)))", t);
        out += fmt::format("highp {0} glint_divisor(highp {0} x, uint b) {{ if ({1}) {{ glint_flags |= 1u << b; "
                           "if (glint_resolve == 1) return {2}; if (glint_resolve == 2) return {3}; }} return x; }} ",
                           t, zero, r1, r2);
    }
    for (const char* t : {"int", "ivec2", "ivec3", "ivec4", "uint", "uvec2", "uvec3", "uvec4", "mat2", "mat3", "mat4"})
        out += fmt::format("highp {0} glint_divisor(highp {0} x, uint b) {{ return x; }} ", t);
    return out;
}

// One overload per genType: sets bit b when any component is outside the
// domain, and returns what the builtin returns for the same arguments.
std::string helpers(Stage stage) {
    std::string out = "highp uint glint_flags = 0u; uniform highp int glint_resolve; ";
    out += stage == Stage::vertex ? "out highp vec4 glint_vf0; out highp vec4 glint_vf1; "
                                  : "in highp vec4 glint_vf0; in highp vec4 glint_vf1; ";
    for (const auto& w : kWrapped) {
        for (int n = 1; n <= 4; ++n) {
            const std::string t = n == 1 ? "float" : fmt::format("vec{}", n);
            const bool two = w.function == "pow";
            const std::string params = two ? fmt::format("highp {0} x, highp {0} y", t) : fmt::format("highp {} x", t);
            const std::string call = two ? fmt::format("{}(x, y)", w.function) : fmt::format("{}(x)", w.function);
            std::string test;
            if (w.function == "normalize")
                test = n == 1 ? "x == 0.0" : fmt::format("x == {}(0.0)", t);
            else if (n == 1)
                test = domain_error(w.function, "x", "y");
            if (test.empty()) test = "glint_bad";
            const std::string loop =
                test == "glint_bad" ? fmt::format("bool glint_bad = false; for (int i = 0; i < {}; ++i) if ({}) glint_bad = true; ",
                                                  n, domain_error(w.function, "x[i]", "y[i]"))
                                    : "";
            // glint_resolve (0 unless the sanitizer's resolution renders set it): the result an
            // implementation might give instead, 0 or 1, to see whether the value decides a pixel.
            const auto [alt1, alt2] = alternatives(w.function, t);
            out += fmt::format("highp {0} glint_{1}({2}, uint b) {{ {3}if ({4}) {{ glint_flags |= 1u << b; "
                               "if (glint_resolve == 1) return {6}; if (glint_resolve == 2) return {7}; }} "
                               "return {5}; }} ",
                               t, w.function, params, loop, test, call, alt1, alt2);
        }
    }
    out += divisor_helpers();
    return out;
}

// The token matching the bracket at `open` ("(" or "["), or toks.size().
size_t matching(const std::vector<const Token*>& toks, size_t open) {
    const std::string_view o = toks[open]->spelling, c = o == "(" ? ")" : "]";
    for (int level = 0; open < toks.size(); ++open) {
        if (toks[open]->is(o)) ++level;
        if (toks[open]->is(c) && --level == 0) return open;
    }
    return toks.size();
}

// The last token of the divisor starting at `i`: one identifier or one
// parenthesised group, then `.member`, `[index]` and call suffixes; 0 when
// the divisor is anything else (a literal, a unary minus: left alone).
size_t divisor_end(const std::vector<const Token*>& toks, size_t i) {
    if (i >= toks.size()) return 0;
    size_t last;
    if (toks[i]->kind == TokenKind::identifier) {
        last = i;
    } else if (toks[i]->is("(")) {
        last = matching(toks, i);
        if (last >= toks.size()) return 0;
    } else {
        return 0;
    }
    while (last + 1 < toks.size()) {
        const Token& n = *toks[last + 1];
        if (n.is(".") && last + 2 < toks.size() && toks[last + 2]->kind == TokenKind::identifier) {
            last += 2;
        } else if (n.is("[") || (n.is("(") && toks[last]->kind == TokenKind::identifier)) {
            const size_t close = matching(toks, last + 1);
            if (close >= toks.size()) return 0;
            last = close;
        } else {
            break;
        }
    }
    // `b++` / `b--`: the suffix would apply to the call.
    if (last + 1 < toks.size() && (toks[last + 1]->is("++") || toks[last + 1]->is("--"))) return 0;
    return last;
}

// `a /= ...`: the right-hand side, up to the statement's `;` (or a `,` or `)`
// closing it at its own level, as in a for loop's increment); 0 when empty.
size_t assigned_end(const std::vector<const Token*>& toks, size_t i) {
    int level = 0;
    for (size_t j = i; j < toks.size(); ++j) {
        const Token& t = *toks[j];
        if (t.is("(") || t.is("[")) ++level;
        if (t.is(")") || t.is("]")) {
            if (level == 0) return j > i ? j - 1 : 0;
            --level;
        }
        if (level == 0 && (t.is(";") || t.is(",") || t.is("{") || t.is("}"))) return j > i ? j - 1 : 0;
    }
    return 0;
}

bool is_type_name(std::string_view s) {
    static const std::set<std::string_view> types = {"float", "int", "uint", "bool", "vec2", "vec3", "vec4",
                                                     "ivec2", "ivec3", "ivec4", "uvec2", "uvec3", "uvec4",
                                                     "mat2", "mat3", "mat4"};
    return types.count(s) > 0;
}

// Whether first..last names something other than a constructor: a divisor of
// literals only (`(2.0 * 3.0)`, `float(3)`) cannot be zero by surprise.
bool names_a_variable(const std::vector<const Token*>& toks, size_t first, size_t last) {
    for (size_t j = first; j <= last; ++j)
        if (toks[j]->kind == TokenKind::identifier && !is_type_name(toks[j]->spelling)) return true;
    return false;
}

// Whether token i is inside a `const` declaration (its statement starts after
// the last `;`, `{` or `}`): its initialiser must stay a constant expression.
bool in_const_declaration(const std::vector<const Token*>& toks, size_t i) {
    for (size_t j = i; j > 0; --j) {
        const Token& t = *toks[j - 1];
        if (t.is(";") || t.is("{") || t.is("}")) return false;
        if (t.is("const")) return true;
    }
    return false;
}

struct Output {
    std::string name, type;
};

// The generated main: the student's, then the output check, then the flags handed on.
std::string generated_main(Stage stage, const std::vector<Output>& outputs) {
    std::string nan;
    for (const auto& o : outputs)
        nan += o.type == "float" ? fmt::format(" || isnan({0}) || isinf({0})", o.name)
                                 : fmt::format(" || any(isnan({0})) || any(isinf({0}))", o.name);
    const int output_bit = stage == Stage::vertex ? kOutputBitVertex : kOutputBitFragment;
    std::string out = " void main() { glint_main();";
    if (!nan.empty()) out += fmt::format(" if (false{}) glint_flags |= 1u << {}u;", nan, output_bit);
    if (stage == Stage::vertex) {
        out += " glint_vf0 = vec4((uvec4(glint_flags) >> uvec4(0u, 1u, 2u, 3u)) & uvec4(1u));"
               " glint_vf1 = vec4((uvec4(glint_flags) >> uvec4(4u, 5u, 6u, 7u)) & uvec4(1u));";
    } else {
        out += " uvec4 glint_a = uvec4(greaterThan(glint_vf0, vec4(0.0))) << uvec4(0u, 1u, 2u, 3u);"
               " uvec4 glint_c = uvec4(greaterThan(glint_vf1, vec4(0.0))) << uvec4(4u, 5u, 6u, 7u);"
               " glint_sanitizer = uvec4(glint_flags, glint_a.x | glint_a.y | glint_a.z | glint_a.w | glint_c.x | "
               "glint_c.y | glint_c.z | glint_c.w, 0u, 1u);";
    }
    return out + " }";
}

struct StageResult {
    bool ok = false;
    std::string why_not;
    std::string text;
    std::vector<SanitizerSite> sites;
    size_t uninstrumented = 0;
};

StageResult instrument_stage(const ShaderFile& file, Stage stage) {
    StageResult r;
    const TokenizedSource src = tokenize_glsl(file.text);
    std::vector<const Token*> toks;
    for (const Token& t : src.tokens)
        if (t.directive < 0) toks.push_back(&t);
    for (const Token& t : src.tokens)
        if (t.directive >= 0 && t.kind == TokenKind::identifier && (wrapped(t.spelling) || t.is("main"))) {
            r.why_not = "a directive names a function the sanitizer wraps";
            return r;
        }
    SourceRewriter edit(file.text);
    std::vector<Output> outputs;
    if (stage == Stage::vertex) outputs.push_back({"gl_Position", "vec4"});
    std::vector<bool> code;  // per open brace: inside a function body
    size_t first_function = toks.size();
    bool saw_main = false, has_output_location = false;
    const Token* first_output_qualifier = nullptr;
    int fragment_outputs = 0;
    const int site_bits = stage == Stage::vertex ? kVertexSiteBits : kFragmentSiteBits;
    int next_bit = 0;
    struct Closer {
        const Token* token;
        bool after;
        std::string text;
    };
    std::vector<Closer> closers;
    for (size_t i = 0; i < toks.size(); ++i) {
        const Token& t = *toks[i];
        const bool in_body = !code.empty() && code.front();
        if (t.is("{")) {
            const bool body = code.empty() && i > 0 && toks[i - 1]->is(")");
            code.push_back(code.empty() ? body : code.front());
            if (body && first_function == toks.size()) {
                // Back to the statement start: the return type after the last ';' or '}' at file scope.
                size_t j = i;
                while (j > 0 && !toks[j - 1]->is(";") && !toks[j - 1]->is("}")) --j;
                first_function = j;
            }
            continue;
        }
        if (t.is("}")) {
            if (!code.empty()) code.pop_back();
            continue;
        }
        if (code.empty()) {
            // File scope: an output declaration `[layout(...)] [qualifiers] out TYPE NAME;`.
            if (t.is("main") && i + 1 < toks.size() && toks[i + 1]->is("(")) {
                edit.replace(t, "glint_main");
                saw_main = true;
            }
            if (t.is("out")) {
                size_t j = i + 1;
                while (j < toks.size() && (toks[j]->is("highp") || toks[j]->is("mediump") || toks[j]->is("lowp"))) ++j;
                if (j + 2 < toks.size() && toks[j + 2]->is(";")) {
                    if (is_float_type(toks[j]->spelling)) outputs.push_back({std::string(toks[j + 1]->spelling), std::string(toks[j]->spelling)});
                    if (stage == Stage::fragment) {
                        ++fragment_outputs;
                        // Statement start of this declaration: does it carry a layout?
                        size_t k = i;
                        while (k > 0 && !toks[k - 1]->is(";") && !toks[k - 1]->is("}")) --k;
                        bool layout = false;
                        for (size_t m = k; m < i; ++m) layout = layout || toks[m]->is("layout");
                        has_output_location = has_output_location || layout;
                        if (!first_output_qualifier) first_output_qualifier = toks[k];
                    }
                }
            }
            continue;
        }
        if (!in_body) continue;
        if ((t.is("/") || t.is("/=")) && !in_const_declaration(toks, i)) {
            const size_t last = t.is("/") ? divisor_end(toks, i + 1) : assigned_end(toks, i + 1);
            if (last == 0 || !names_a_variable(toks, i + 1, last)) continue;
            if (next_bit >= site_bits) {
                ++r.uninstrumented;
                continue;
            }
            const int bit = next_bit++;
            edit.insert_before(*toks[i + 1], "glint_divisor(");
            closers.push_back({toks[last], true, fmt::format(", {}u)", bit)});
            r.sites.push_back({SanitizerOp::division_by_zero, stage, bit, t.line - file.prelude_lines});
            continue;
        }
        const Wrapped* w = wrapped(t.spelling);
        if (!w || i + 1 >= toks.size() || !toks[i + 1]->is("(") || (i > 0 && toks[i - 1]->is("."))) continue;
        // Its closing parenthesis.
        size_t close = i + 1;
        for (int level = 0; close < toks.size(); ++close) {
            if (toks[close]->is("(")) ++level;
            if (toks[close]->is(")") && --level == 0) break;
        }
        if (close >= toks.size()) continue;
        if (next_bit >= site_bits) {
            ++r.uninstrumented;
            continue;
        }
        const int bit = next_bit++;
        edit.replace(t, fmt::format("glint_{}", w->function));
        closers.push_back({toks[close], false, fmt::format(", {}u", bit)});
        r.sites.push_back({w->op, stage, bit, t.line - file.prelude_lines});
    }
    // Closing insertions that meet at one place (`pow(a, b / c)`: c's end is
    // pow's `)`) must come out innermost first: the later-opened construct is
    // the inner one, so they are made in reverse.
    for (auto c = closers.rbegin(); c != closers.rend(); ++c)
        c->after ? edit.insert_after(*c->token, c->text) : edit.insert_before(*c->token, c->text);
    if (!saw_main) {
        r.why_not = "no main";
        return r;
    }
    if (stage == Stage::fragment) {
        if (fragment_outputs != 1 || has_output_location == false) {
            if (fragment_outputs != 1) {
                r.why_not = "the sanitizer handles one fragment output";
                return r;
            }
            edit.insert_before(*first_output_qualifier, "layout(location = 0) ");
        }
    }
    if (first_function >= toks.size()) {
        r.why_not = "no function body";
        return r;
    }
    edit.insert_before(*toks[first_function],
                       helpers(stage) +
                           (stage == Stage::fragment ? "layout(location = 1) out highp uvec4 glint_sanitizer; " : ""));
    edit.insert_after(*toks.back(), generated_main(stage, outputs));
    r.text = edit.result();
    r.sites.push_back({SanitizerOp::nan_or_inf_output, stage, stage == Stage::vertex ? kOutputBitVertex : kOutputBitFragment, 0});
    r.ok = true;
    return r;
}

}  // namespace

std::string sanitizer_op_words(SanitizerOp op) {
    switch (op) {
        case SanitizerOp::pow_undefined: return "pow(x, y) with x < 0, or x = 0 and y <= 0";
        case SanitizerOp::normalize_zero: return "normalize of a zero vector";
        case SanitizerOp::inversesqrt_domain: return "inversesqrt(x) with x <= 0";
        case SanitizerOp::sqrt_negative: return "sqrt(x) with x < 0";
        case SanitizerOp::log_domain: return "log(x) or log2(x) with x <= 0";
        case SanitizerOp::division_by_zero: return "division by zero";
        case SanitizerOp::nan_or_inf_output: return "NaN or Inf in an output";
    }
    return "?";
}

std::string sanitizer_op_name(SanitizerOp op) {
    switch (op) {
        case SanitizerOp::pow_undefined: return "pow";
        case SanitizerOp::normalize_zero: return "normalize";
        case SanitizerOp::inversesqrt_domain: return "inversesqrt";
        case SanitizerOp::sqrt_negative: return "sqrt";
        case SanitizerOp::log_domain: return "log";
        case SanitizerOp::division_by_zero: return "division";
        case SanitizerOp::nan_or_inf_output: return "nan-or-inf-output";
    }
    return "?";
}

InstrumentedPair instrument_for_sanitizer(const ShaderPair& pair) {
    InstrumentedPair out;
    out.pair = pair;
    for (Stage stage : {Stage::vertex, Stage::fragment}) {
        const ShaderFile& f = pair[stage];
        const GlslVersion v = detect_version(f.text);
        if (!v.es || v.number != 300) {
            out.why_not = "the sanitizer instruments GLSL ES 3.00 only";
            return out;
        }
        StageResult r = instrument_stage(f, stage);
        if (!r.ok) {
            out.why_not = r.why_not;
            return out;
        }
        (stage == Stage::vertex ? out.pair.vertex : out.pair.fragment).text = std::move(r.text);
        out.sites.insert(out.sites.end(), r.sites.begin(), r.sites.end());
        out.uninstrumented += r.uninstrumented;
    }
    out.ok = true;
    return out;
}

std::vector<const SanitizerSite*> sites_of(const InstrumentedPair& p, uint32_t fragment_flags, uint32_t vertex_flags) {
    std::vector<const SanitizerSite*> out;
    for (const auto& s : p.sites) {
        const uint32_t word = s.stage == Stage::vertex ? vertex_flags : fragment_flags;
        if (word & (1u << unsigned(s.bit))) out.push_back(&s);
    }
    return out;
}

}  // namespace glint
