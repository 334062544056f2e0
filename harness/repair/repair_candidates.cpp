#include "repair/repair_candidates.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "shader/glsl_tokens.hpp"
#include "shader/source_rewriter.hpp"

namespace glint {
namespace {

constexpr size_t npos = size_t(-1);

// One stage's tokens and which of them an edit may touch.
struct Stream {
    Stage stage;
    const TokenizedSource& src;
    std::vector<bool> editable;
    std::map<size_t, size_t> match;  // bracket -> its partner, both ways

    size_t size() const { return src.tokens.size(); }
    const Token& at(size_t i) const { return src.tokens[i]; }
    bool is(size_t i, std::string_view s) const { return i < size() && at(i).is(s); }
    bool ident(size_t i) const { return i < size() && at(i).kind == TokenKind::identifier; }
    bool span_editable(size_t a, size_t b) const {
        if (a > b || b >= size()) return false;
        for (size_t k = a; k <= b; ++k)
            if (!editable[k]) return false;
        return true;
    }
    size_t partner(size_t i) const {
        const auto it = match.find(i);
        return it == match.end() ? npos : it->second;
    }
    // The tokens [a, b] as one line of text: spellings, a space where the source had whitespace.
    std::string text(size_t a, size_t b) const {
        std::string out;
        for (size_t k = a; k <= b; ++k) {
            if (k > a && at(k).offset > at(k - 1).end()) out += ' ';
            out += at(k).spelling;
        }
        return out;
    }
};

Stream make_stream(Stage stage, const TokenizedSource& src) {
    Stream s{stage, src, std::vector<bool>(src.tokens.size(), true), {}};
    // Directives and everything between #if/#ifdef/#ifndef and its #endif
    // (it may be disabled) stay as they are.
    int depth = 0;
    for (const Directive& d : src.directives) (void)d;
    std::vector<size_t> open;
    for (size_t i = 0; i < src.tokens.size(); ++i) {
        const Token& t = src.tokens[i];
        if (const Directive* d = src.directive_of(t)) {
            s.editable[i] = false;
            if (size_t(t.directive) < src.directives.size() && i == d->first_token) {
                if (d->name == "if" || d->name == "ifdef" || d->name == "ifndef") ++depth;
                if (d->name == "endif" && depth > 0) --depth;
            }
            continue;
        }
        if (depth > 0) s.editable[i] = false;
        if (t.is("(") || t.is("[")) open.push_back(i);
        if ((t.is(")") || t.is("]")) && !open.empty()) {
            s.match[open.back()] = i;
            s.match[i] = open.back();
            open.pop_back();
        }
    }
    return s;
}

// The last token of the primary expression (with calls, swizzles, indexing) starting at i.
size_t primary_end(const Stream& s, size_t i) {
    if (i >= s.size()) return npos;
    size_t e;
    if (s.ident(i)) {
        e = i;
        if (s.is(i + 1, "(")) e = s.partner(i + 1);
    } else if (s.at(i).kind == TokenKind::number) {
        e = i;
    } else if (s.is(i, "(")) {
        e = s.partner(i);
    } else {
        return npos;
    }
    while (e != npos) {
        if (s.is(e + 1, ".") && s.ident(e + 2)) e += 2;
        else if (s.is(e + 1, "[")) e = s.partner(e + 1);
        else break;
    }
    return e;
}

// The first token of the primary expression ending at i.
size_t primary_start(const Stream& s, size_t i) {
    if (i >= s.size()) return npos;
    size_t b;
    if (s.ident(i) || s.at(i).kind == TokenKind::number) {
        b = i;
    } else if (s.is(i, ")")) {
        b = s.partner(i);
        if (b != npos && b > 0 && s.ident(b - 1)) --b;
    } else if (s.is(i, "]")) {
        b = s.partner(i);
        return b == npos || b == 0 ? npos : primary_start(s, b - 1);
    } else {
        return npos;
    }
    if (b != npos && s.ident(b) && b >= 2 && s.is(b - 1, ".")) return primary_start(s, b - 2);
    return b;
}

// The top-level arguments of the call whose '(' is at `open`: [first, last] each.
std::vector<std::pair<size_t, size_t>> arguments(const Stream& s, size_t open) {
    std::vector<std::pair<size_t, size_t>> out;
    const size_t close = s.partner(open);
    if (close == npos || close == open + 1) return out;
    size_t start = open + 1;
    for (size_t k = open + 1; k < close; ++k) {
        if ((s.is(k, "(") || s.is(k, "[")) && s.partner(k) != npos) {
            k = s.partner(k);
            continue;
        }
        if (s.is(k, ",")) {
            out.push_back({start, k - 1});
            start = k + 1;
        }
    }
    out.push_back({start, close - 1});
    return out;
}

bool is_type(std::string_view t) {
    for (std::string_view n : {"float", "vec2", "vec3", "vec4", "mat3", "mat4", "int", "bool", "void", "highp",
                                "mediump", "lowp", "in", "out", "uniform", "varying", "attribute", "const"})
        if (t == n) return true;
    return false;
}

// A read of `name` at i: not its declaration, not a member, not assigned to.
bool is_read(const Stream& s, size_t i) {
    if (i > 0 && (s.is(i - 1, ".") || is_type(s.at(i - 1).spelling))) return false;
    if (s.is(i + 1, "=") || s.is(i + 1, "+=") || s.is(i + 1, "-=") || s.is(i + 1, "*=")) return false;
    return true;
}

struct Builder {
    std::vector<CandidateEdit> out;
    void add(const Stream& s, RepairEdit kind, std::vector<TokenOp> ops) {
        for (const TokenOp& op : ops)
            if (!s.span_editable(op.first, op.last)) return;
        out.push_back({kind, s.stage, std::move(ops)});
    }
    static TokenOp wrap(size_t a, size_t b, std::string before, std::string after) {
        return {a, b, false, "", std::move(before), std::move(after)};
    }
    static TokenOp replace(size_t a, size_t b, std::string with) { return {a, b, true, std::move(with), "", ""}; }
};

// Declared vector inputs of the fragment stage (interpolated values).
std::vector<std::string> interpolated_vectors(const Stream& s) {
    std::vector<std::string> out;
    for (size_t i = 0; i + 2 < s.size(); ++i) {
        if (!(s.is(i, "in") || s.is(i, "varying"))) continue;
        size_t k = i + 1;
        if (s.is(k, "highp") || s.is(k, "mediump") || s.is(k, "lowp")) ++k;
        if ((s.is(k, "vec3") || s.is(k, "vec4")) && s.ident(k + 1)) out.emplace_back(s.at(k + 1).spelling);
    }
    return out;
}

void normalize_reads(const Stream& s, Builder& b) {
    // Reads of interpolated vectors (fragment stage).
    if (s.stage == Stage::fragment) {
        const auto names = interpolated_vectors(s);
        for (size_t i = 0; i < s.size(); ++i) {
            if (!s.ident(i) || std::find(names.begin(), names.end(), s.at(i).spelling) == names.end()) continue;
            if (!is_read(s, i)) continue;
            if (i >= 2 && s.is(i - 1, "(") && s.is(i - 2, "normalize") && s.is(i + 1, ")")) continue;
            b.add(s, RepairEdit::normalize_read, {Builder::wrap(i, i, "normalize(", ")")});
        }
    }
    // The value a local vector is initialised with: `vec3 l = lightPosition - p;`.
    for (size_t i = 0; i + 3 < s.size(); ++i) {
        if (!s.is(i, "vec3") || !s.ident(i + 1) || !s.is(i + 2, "=")) continue;
        size_t e = i + 3;
        while (e < s.size() && !s.is(e, ";") && !s.is(e, ",")) {
            if ((s.is(e, "(") || s.is(e, "[")) && s.partner(e) != npos) e = s.partner(e);
            ++e;
        }
        if (e >= s.size() || e == i + 3) continue;
        const size_t first = i + 3, last = e - 1;
        if (s.is(first, "normalize") && s.partner(first + 1) == last) continue;
        b.add(s, RepairEdit::normalize_read, {Builder::wrap(first, last, "normalize(", ")")});
    }
}

void reflect_edits(const Stream& s, Builder& b) {
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "reflect") || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        if (args.size() != 2) continue;
        const auto [a0, a1] = args[0];
        const auto [c0, c1] = args[1];
        b.add(s, RepairEdit::swap_reflect_arguments,
              {Builder::replace(a0, c1, s.text(c0, c1) + ", " + s.text(a0, a1))});
        if (s.is(a0, "-") && a1 > a0) b.add(s, RepairEdit::negate_reflect_incident, {Builder::replace(a0, a0, "")});
        else b.add(s, RepairEdit::negate_reflect_incident, {Builder::wrap(a0, a1, "-(", ")")});
    }
}

bool binary_left_context(const Stream& s, size_t start) {
    return start == 0 || !(s.is(start - 1, "*") || s.is(start - 1, "/") || s.is(start - 1, "-") || s.is(start - 1, "."));
}

void reverse_differences(const Stream& s, const Reflection& r, Builder& b) {
    for (size_t i = 1; i + 1 < s.size(); ++i) {
        if (!s.is(i, "-")) continue;
        const size_t le = i - 1;
        const size_t ls = primary_start(s, le);
        if (ls == npos) continue;  // unary minus
        const size_t re = primary_end(s, i + 1);
        if (re == npos || s.is(re + 1, "*") || s.is(re + 1, "/") || s.is(re + 1, ".")) continue;
        if (!binary_left_context(s, ls)) continue;
        b.add(s, RepairEdit::reverse_difference, {Builder::replace(ls, re, s.text(i + 1, re) + " - " + s.text(ls, le))});
    }
    // A direction read as it is or negated: `normalize(lightDirection)` for `-lightDirection`.
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i)) continue;
        const std::string name(s.at(i).spelling);
        const bool vec3 = std::any_of(r.uniforms.begin(), r.uniforms.end(), [&](const ReflectedVariable& u) {
            return u.name == name && u.type == GlslType::vec3;
        });
        if (!vec3 || s.is(i + 1, ".") || s.is(i + 1, "[")) continue;
        // A unary minus already on the read, on `(read)` or on `normalize(read)` is dropped; else one is added.
        const auto unary_minus_at = [&](size_t k) {
            return k < s.size() && s.is(k, "-") && (k == 0 || primary_start(s, k - 1) == npos);
        };
        const bool alone = i > 0 && s.is(i - 1, "(") && s.partner(i - 1) == i + 1;
        if (unary_minus_at(i - 1)) {
            b.add(s, RepairEdit::reverse_difference, {Builder::replace(i - 1, i - 1, "")});
        } else if (alone && i >= 2 && unary_minus_at(i - 2)) {
            b.add(s, RepairEdit::reverse_difference, {Builder::replace(i - 2, i - 2, "")});
        } else if (alone && i >= 3 && s.ident(i - 2) && unary_minus_at(i - 3)) {
            b.add(s, RepairEdit::reverse_difference, {Builder::replace(i - 3, i - 3, "")});
        } else {
            const bool bare = i > 0 && (s.is(i - 1, "(") || s.is(i - 1, ",") || s.is(i - 1, "=") || s.is(i - 1, "?") ||
                                        s.is(i - 1, ":")) &&
                              (s.is(i + 1, ")") || s.is(i + 1, ",") || s.is(i + 1, ";") || s.is(i + 1, ":"));
            b.add(s, RepairEdit::reverse_difference, {Builder::wrap(i, i, bare ? "-" : "(-", bare ? "" : ")")});
        }
    }
}

void clamp_dots(const Stream& s, Builder& b) {
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "dot") || !s.is(i + 1, "(")) continue;
        const size_t close = s.partner(i + 1);
        if (close == npos) continue;
        if (i >= 2 && s.is(i - 1, "(") && (s.is(i - 2, "max") || s.is(i - 2, "clamp"))) continue;
        if (i >= 2 && s.is(i - 1, "(") && s.is(i - 2, "abs") && s.partner(i - 1) == close + 1) {
            b.add(s, RepairEdit::clamp_dot, {Builder::replace(i - 2, i - 2, "max"), Builder::wrap(close + 1, close + 1, ", 0.0", "")});
            continue;
        }
        b.add(s, RepairEdit::clamp_dot, {Builder::wrap(i, close, "max(", ", 0.0)")});
    }
}

std::optional<GlslType> uniform_type(const Reflection& r, std::string_view name) {
    for (const auto& u : r.uniforms)
        if (u.name == name && u.array_size == 1) return u.type;
    return std::nullopt;
}

void swap_uniforms(const Stream& s, const Reflection& r, Builder& b) {
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(")) continue;
        const auto type = uniform_type(r, s.at(i).spelling);
        if (!type || *type == GlslType::bool_ || *type == GlslType::int_) continue;
        for (const auto& u : r.uniforms)
            if (u.type == *type && u.array_size == 1 && u.name != s.at(i).spelling && u.name.find('.') == std::string::npos)
                b.add(s, RepairEdit::swap_uniform, {Builder::replace(i, i, u.name)});
    }
}

void literals_to_uniforms(const Stream& s, const Reflection& r, Builder& b) {
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "pow") || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        if (args.size() != 2 || args[1].first != args[1].second || s.at(args[1].first).kind != TokenKind::number) continue;
        for (const auto& u : r.uniforms)
            if (u.type == GlslType::float_ && u.array_size == 1)
                b.add(s, RepairEdit::literal_to_uniform, {Builder::replace(args[1].first, args[1].first, u.name)});
    }
}

void factors(const Stream& s, const Reflection& r, Builder& b) {
    for (size_t i = 1; i + 1 < s.size(); ++i) {
        if (!s.is(i, "*")) continue;
        const size_t ls = primary_start(s, i - 1);
        const size_t re = primary_end(s, i + 1);
        if (ls != npos && binary_left_context(s, ls)) b.add(s, RepairEdit::remove_factor, {Builder::replace(ls, i, "")});
        if (re != npos && !s.is(re + 1, ".")) b.add(s, RepairEdit::remove_factor, {Builder::replace(i, re, "")});
    }
    // A colour factor added to a product that has a colour or coefficient uniform in it.
    std::vector<std::string> colours;
    for (const auto& u : r.uniforms)
        if (u.type == GlslType::vec3 && u.array_size == 1 && u.name.find("olor") != std::string::npos) colours.push_back(u.name);
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(")) continue;
        const auto type = uniform_type(r, s.at(i).spelling);
        if (!type || !(*type == GlslType::vec3 || *type == GlslType::float_)) continue;
        if (!(s.is(i + 1, "*") || (i > 0 && s.is(i - 1, "*")))) continue;
        for (const auto& c : colours)
            if (c != s.at(i).spelling) b.add(s, RepairEdit::add_factor, {Builder::wrap(i, i, "", " * " + c)});
    }
}

void inverse_transposes(const Stream& s, const Reflection& r, Builder& b) {
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i)) continue;
        const auto type = uniform_type(r, s.at(i).spelling);
        if (!type || !(*type == GlslType::mat4 || *type == GlslType::mat3)) continue;
        b.add(s, RepairEdit::inverse_transpose_normal, {Builder::wrap(i, i, "transpose(inverse(", "))")});
    }
}

void alpha_and_gamma(const Stream& s, Builder& b) {
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (s.is(i, "pow") && s.is(i + 1, "(")) {
            const auto args = arguments(s, i + 1);
            const std::string exponent = args.size() == 2 ? s.text(args[1].first, args[1].second) : "";
            if (exponent.find("2.2") != std::string::npos || exponent.find("0.45") != std::string::npos ||
                exponent.find(".454") != std::string::npos)
                b.add(s, RepairEdit::drop_gamma_pow,
                      {Builder::replace(i, i + 1, "("),
                       Builder::replace(args[0].second + 1, s.partner(i + 1), ")")});
        }
        if (s.stage == Stage::fragment && s.is(i, "vec4") && s.is(i + 1, "(") && i >= 2 && s.is(i - 1, "=")) {
            const auto args = arguments(s, i + 1);
            if ((args.size() == 2 || args.size() == 4) && s.text(args.back().first, args.back().second) != "1.0")
                b.add(s, RepairEdit::alpha_one, {Builder::replace(args.back().first, args.back().second, "1.0")});
        }
    }
}

// The ambient term (add_ambient, remove_ambient). Its coefficient is a float
// uniform named ka (or *ambient*); the handout's term is ka * objectColor *
// lightColor (the reference: (ka + I_d) * objectColor * lightColor + ...).
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): reads as 'name has part', like string::find
bool lower_has(std::string_view name, std::string_view part) {
    std::string low(name);
    std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return low.find(part) != std::string::npos;
}

// `uniform [precision] TYPE a, b;` of this stage: an inactive uniform (a ka
// never read) is not in glslang's reflection, but the student declared it.
std::vector<std::pair<std::string, std::string>> declared_uniforms(const Stream& s) {
    std::vector<std::pair<std::string, std::string>> out;  // (type, name)
    for (size_t i = 0; i + 2 < s.size(); ++i) {
        if (!s.is(i, "uniform")) continue;
        size_t k = i + 1;
        if (s.is(k, "highp") || s.is(k, "mediump") || s.is(k, "lowp")) ++k;
        if (!s.ident(k)) continue;
        const std::string type(s.at(k).spelling);
        for (++k; s.ident(k); k += 2) {
            out.emplace_back(type, std::string(s.at(k).spelling));
            if (!s.is(k + 1, ",")) break;
        }
    }
    return out;
}

struct AmbientNames {
    std::string coefficient, object_colour, light_colour;  // "" where the stage declares none
    std::vector<std::string> reads;  // the coefficient and locals that hold only the ambient term
};

AmbientNames ambient_names(const Stream& s) {
    AmbientNames a;
    for (const auto& [type, name] : declared_uniforms(s)) {
        if (type == "float" && a.coefficient.empty() && (name == "ka" || name == "Ka" || lower_has(name, "ambient")))
            a.coefficient = name;
        if (type == "vec3" && lower_has(name, "color") && !lower_has(name, "ambient")) {
            if (lower_has(name, "light")) {
                if (a.light_colour.empty()) a.light_colour = name;
            } else if (a.object_colour.empty()) {
                a.object_colour = name;
            }
        }
    }
    if (a.coefficient.empty()) return a;
    a.reads.push_back(a.coefficient);
    // `float Ia = ka;`, `vec3 ambient = ka * objectColor;`: a product holding an ambient read, no sum.
    for (size_t i = 0; i + 3 < s.size(); ++i) {
        if (!(s.is(i, "float") || s.is(i, "vec3")) || !s.ident(i + 1) || !s.is(i + 2, "=")) continue;
        bool ambient = false, sum = false;
        size_t e = i + 3;
        for (; e < s.size() && !s.is(e, ";"); ++e) {
            if (s.is(e, "+") || s.is(e, "-") || s.is(e, "?")) sum = true;
            if (s.ident(e) && std::find(a.reads.begin(), a.reads.end(), s.at(e).spelling) != a.reads.end()) ambient = true;
        }
        if (ambient && !sum) a.reads.emplace_back(s.at(i + 1).spelling);
    }
    return a;
}

bool term_stop(const Stream& s, size_t k) {
    for (std::string_view t : {"(", ")", "[", "]", ",", "=", ";", "?", ":", "+", "-", "{", "}", "+=", "-=", "*=", "/=", "return"})
        if (s.is(k, t)) return true;
    return false;
}

// The product term that ends right before the operator at i: its first token.
size_t term_before(const Stream& s, size_t i) {
    size_t k = i;
    while (k > 0) {
        const size_t p = k - 1;
        if ((s.is(p, ")") || s.is(p, "]")) && s.partner(p) != npos) {
            k = s.partner(p);
            if (k > 0 && s.ident(k - 1)) --k;
            continue;
        }
        if (term_stop(s, p)) break;
        k = p;
    }
    return k < i ? k : npos;
}

// The product term that starts right after the operator at i: its last token.
size_t term_after(const Stream& s, size_t i) {
    size_t k = i;
    while (k + 1 < s.size()) {
        const size_t n = k + 1;
        if (s.ident(n) && s.is(n + 1, "(") && s.partner(n + 1) != npos) {
            k = s.partner(n + 1);
            continue;
        }
        if (s.is(n, "(") && s.partner(n) != npos) {
            k = s.partner(n);
            continue;
        }
        if (term_stop(s, n) && !s.is(n, "[")) break;
        if (s.is(n, "[") && s.partner(n) != npos) {
            k = s.partner(n);
            continue;
        }
        k = n;
    }
    return k > i ? k : npos;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a token range [a, b], first then last
bool reads_any(const Stream& s, size_t a, size_t b, const std::vector<std::string>& names) {
    for (size_t k = a; k <= b && k < s.size(); ++k)
        if (s.ident(k) && is_read(s, k) && std::find(names.begin(), names.end(), s.at(k).spelling) != names.end())
            return true;
    return false;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a token range [a, b], first then last
bool has_top_level(const Stream& s, size_t a, size_t b, std::string_view op) {
    for (size_t k = a; k <= b && k < s.size(); ++k) {
        if ((s.is(k, "(") || s.is(k, "[")) && s.partner(k) != npos) {
            k = s.partner(k);
            continue;
        }
        if (s.is(k, op)) return true;
    }
    return false;
}

void remove_ambient(const Stream& s, const AmbientNames& a, Builder& b) {
    if (a.reads.empty()) return;
    for (size_t i = 1; i + 1 < s.size(); ++i) {
        // `color += Ia * objectColor * lightColor;`: the whole statement.
        if (s.is(i, "+=")) {
            const size_t end = term_after(s, i);
            const size_t lhs = primary_start(s, i - 1);
            if (end != npos && lhs != npos && s.is(end + 1, ";") && reads_any(s, i + 1, end, a.reads))
                b.add(s, RepairEdit::remove_ambient, {Builder::replace(lhs, end + 1, "")});
            continue;
        }
        if (!s.is(i, "+")) continue;
        // `ambient + diffuse` -> `diffuse`; `diffuse + ambient` -> `diffuse`.
        const size_t left = term_before(s, i);
        if (left != npos && reads_any(s, left, i - 1, a.reads) && !(left > 0 && s.is(left - 1, "-")))
            b.add(s, RepairEdit::remove_ambient, {Builder::replace(left, i, "")});
        const size_t right = term_after(s, i);
        if (right != npos && reads_any(s, i + 1, right, a.reads))
            b.add(s, RepairEdit::remove_ambient, {Builder::replace(i, right, "")});
    }
}

void add_ambient(const Stream& s, const AmbientNames& a, Builder& b) {
    if (a.coefficient.empty()) return;
    std::vector<std::string> terms;
    if (!a.object_colour.empty() && !a.light_colour.empty())
        terms.push_back(a.coefficient + " * " + a.object_colour + " * " + a.light_colour);
    if (!a.object_colour.empty()) terms.push_back(a.coefficient + " * " + a.object_colour);
    if (terms.empty()) return;
    std::vector<std::string> outs;  // the stage's vec3 outputs (a per-vertex colour)
    for (size_t i = 0; i + 2 < s.size(); ++i)
        if (s.is(i, "out") && s.is(i + 1, "vec3") && s.ident(i + 2)) outs.emplace_back(s.at(i + 2).spelling);
    // The value appended to: `E` -> `E + term` (in parentheses where E has a `?:`).
    const auto append = [&](size_t first, size_t last, const std::string& term) {
        const bool wrap = has_top_level(s, first, last, "?");
        b.add(s, RepairEdit::add_ambient, {Builder::wrap(first, last, wrap ? "(" : "", (wrap ? ") + " : " + ") + term)});
    };
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        // A parenthesised sum: `(diffuse + specular) * lightColor` -> `(ka * objectColor + diffuse + specular) * ...`.
        if (s.is(i, "(") && !(i > 0 && (s.ident(i - 1) || s.is(i - 1, "if") || s.is(i - 1, "while") || s.is(i - 1, "for"))) &&
            s.partner(i) != npos &&
            has_top_level(s, i + 1, s.partner(i) - 1, "+"))
            for (const auto& t : terms) b.add(s, RepairEdit::add_ambient, {Builder::wrap(i + 1, i + 1, t + " + ", "")});
        // The colour of the output: `vec4(result, 1.0)` -> `vec4(result + ka * objectColor * lightColor, 1.0)`.
        if (s.stage == Stage::fragment && s.is(i, "vec4") && s.is(i + 1, "(") && i > 0 && s.is(i - 1, "=")) {
            const auto args = arguments(s, i + 1);
            if (args.size() == 2) append(args[0].first, args[0].second, terms.front());
        }
        // A per-vertex colour output: `color = diffuse + specular;`.
        if (s.ident(i) && s.is(i + 1, "=") && std::find(outs.begin(), outs.end(), s.at(i).spelling) != outs.end()) {
            size_t e = i + 2;
            while (e < s.size() && !s.is(e, ";")) e = (s.is(e, "(") && s.partner(e) != npos) ? s.partner(e) + 1 : e + 1;
            if (e < s.size() && e > i + 2) append(i + 2, e - 1, terms.front());
        }
        // `diffuse * objectColor` -> `(ka + diffuse) * objectColor`.
        if (!a.object_colour.empty() && s.is(i, "*") && i > 0 && s.is(i + 1, a.object_colour)) {
            const size_t ls = primary_start(s, i - 1);
            if (ls != npos && binary_left_context(s, ls))
                b.add(s, RepairEdit::add_ambient, {Builder::wrap(ls, i - 1, "(" + a.coefficient + " + ", ")")});
        }
    }
}


// ---- edits1 (issue 20): negate_vector, swap_variable, and the factor, clamp,
// alpha and ambient edits the generic generators above cannot shape. Each is a
// function of its own; they run before the generic ones, so within a kind the
// few edits shaped after a known mistake come first in the search.

// The token at i..: the first top-level occurrence of `op` in [a, b], or npos.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a token range [a, b], first then last
size_t find_top_level(const Stream& s, size_t a, size_t b, std::string_view op) {
    for (size_t k = a; k <= b && k < s.size(); ++k) {
        if ((s.is(k, "(") || s.is(k, "[")) && s.partner(k) != npos) {
            k = s.partner(k);
            continue;
        }
        if (s.is(k, op)) return k;
    }
    return npos;
}

// The `;` that ends the statement whose value starts at i (skipping brackets).
size_t statement_end(const Stream& s, size_t i) {
    for (size_t k = i; k < s.size(); ++k) {
        if ((s.is(k, "(") || s.is(k, "[")) && s.partner(k) != npos) {
            k = s.partner(k);
            continue;
        }
        if (s.is(k, ";") || s.is(k, "{") || s.is(k, "}")) return s.is(k, ";") ? k : npos;
    }
    return npos;
}

bool vector_type(std::string_view t) { return t == "vec3" || t == "vec4"; }

// A local or an input of the stage: `[precision] vec3 name = value;` or `in vec3 name;`.
struct Variable {
    std::string type, name;
    size_t value_first = npos, value_last = npos;  // the initialiser, where there is one
    bool input = false;
};

std::vector<Variable> variables(const Stream& s) {
    std::vector<Variable> out;
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!(s.is(i, "vec3") || s.is(i, "vec4") || s.is(i, "float"))) continue;
        if (!s.ident(i + 1) || is_type(s.at(i + 1).spelling)) continue;
        Variable v{std::string(s.at(i).spelling), std::string(s.at(i + 1).spelling)};
        size_t q = i;
        while (q > 0 && (s.is(q - 1, "highp") || s.is(q - 1, "mediump") || s.is(q - 1, "lowp") || s.is(q - 1, "flat")))
            --q;
        if (q > 0 && (s.is(q - 1, "uniform") || s.is(q - 1, "out"))) continue;
        v.input = q > 0 && (s.is(q - 1, "in") || s.is(q - 1, "varying"));
        if (s.is(i + 2, "=")) {
            const size_t end = statement_end(s, i + 3);
            if (end == npos || end == i + 3) continue;
            v.value_first = i + 3;
            v.value_last = end - 1;
        } else if (!s.is(i + 2, ";") && !s.is(i + 2, ",")) {
            continue;  // a parameter or a function's name
        }
        out.push_back(std::move(v));
    }
    return out;
}

const Variable* variable(const std::vector<Variable>& vs, std::string_view name) {
    for (const Variable& v : vs)
        if (v.name == name) return &v;
    return nullptr;
}

// The uniforms the stage declares that name the light's place or direction
// (not its colour, not the bool that picks the light type).
std::vector<std::string> light_uniforms(const Stream& s) {
    std::vector<std::string> out;
    for (const auto& [type, name] : declared_uniforms(s))
        if ((vector_type(type) || type == "float") && lower_has(name, "light") && !lower_has(name, "col"))
            out.push_back(name);
    return out;
}

// The ops that negate the value [a, b] the way a student would: a unary minus
// dropped, a difference reversed, each branch of a `?:` on its own, through
// normalize() and parentheses; a minus put in front otherwise.
void negate_into(const Stream& s, size_t a, size_t b, std::vector<TokenOp>& ops) {
    if (a > b) return;
    if (const size_t q = find_top_level(s, a, b, "?"); q != npos) {
        const size_t c = find_top_level(s, q + 1, b, ":");
        if (c == npos) return;
        negate_into(s, q + 1, c - 1, ops);
        negate_into(s, c + 1, b, ops);
        return;
    }
    if (s.is(a, "-") && primary_end(s, a + 1) == b) {
        ops.push_back(Builder::replace(a, a, ""));
        return;
    }
    if (s.is(a, "normalize") && s.is(a + 1, "(") && s.partner(a + 1) == b) return negate_into(s, a + 2, b - 1, ops);
    if (s.is(a, "(") && s.partner(a) == b) return negate_into(s, a + 1, b - 1, ops);
    const size_t m = find_top_level(s, a + 1, b, "-");
    if (m != npos && primary_end(s, a) == m - 1 && primary_end(s, m + 1) == b) {
        ops.push_back(Builder::replace(a, b, s.text(m + 1, b) + " - " + s.text(a, m - 1)));
        return;
    }
    if (primary_end(s, a) == b) ops.push_back(Builder::wrap(a, b, "-", ""));
    else ops.push_back(Builder::wrap(a, b, "-(", ")"));
}

// negate_vector: a light vector reversed in every place it is given its value
// (`l = cond ? -normalize(d) : normalize(p - lp)` -> both branches at once),
// and a face normal's cross product with its arguments swapped.
void negate_vectors(const Stream& s, Builder& b) {
    const auto lights = light_uniforms(s);
    std::map<std::string, std::vector<TokenOp>> by_name;
    std::vector<std::string> names;  // in source order
    const auto value = [&](const std::string& name, size_t first, size_t last) {
        if (!reads_any(s, first, last, lights)) return;
        if (by_name.find(name) == by_name.end()) names.push_back(name);
        negate_into(s, first, last, by_name[name]);
    };
    const std::vector<Variable> vs = variables(s);
    for (const Variable& v : vs)
        if (v.type == "vec3" && v.value_first != npos) value(v.name, v.value_first, v.value_last);
    for (size_t i = 0; i + 2 < s.size(); ++i) {
        if (!s.ident(i) || !s.is(i + 1, "=") || (i > 0 && (s.is(i - 1, ".") || is_type(s.at(i - 1).spelling))))
            continue;
        const Variable* v = variable(vs, s.at(i).spelling);
        if (v == nullptr || v->type != "vec3" || v->input) continue;
        const size_t end = statement_end(s, i + 2);
        if (end != npos && end > i + 2) value(v->name, i + 2, end - 1);
    }
    for (const auto& n : names) b.add(s, RepairEdit::negate_vector, by_name[n]);
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "cross") || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        if (args.size() != 2) continue;
        b.add(s, RepairEdit::negate_vector,
              {Builder::replace(args[0].first, args[1].second,
                                s.text(args[1].first, args[1].second) + ", " + s.text(args[0].first, args[0].second))});
    }
}

// The half vector's two summands: `h = normalize(a + b)` -> {a, b}.
std::optional<std::pair<std::string, std::string>> half_vector_of(const Stream& s, const Variable& v) {
    if (v.value_first == npos || !s.is(v.value_first, "normalize") || s.partner(v.value_first + 1) != v.value_last) return {};
    const size_t a = v.value_first + 2;
    if (!s.ident(a) || !s.is(a + 1, "+") || !s.ident(a + 2) || a + 3 != v.value_last) return {};
    return std::pair{std::string(s.at(a).spelling), std::string(s.at(a + 2).spelling)};
}

// swap_variable: the specular cosine of the other model (Phong's <r, v> for
// Blinn-Phong's <n, h> and back), the derivatives of another vector in a face
// normal, a face normal for an interpolated one, a dot of a vector with itself,
// and a reflection formula with n and l swapped.
void swap_specular_vectors(const Stream& s, const std::vector<Variable>& vs, Builder& b) {
    const auto lights = light_uniforms(s);
    const auto is_light = [&](const Variable* v) {
        return v != nullptr && v->value_first != npos && reads_any(s, v->value_first, v->value_last, lights);
    };
    std::vector<std::string> reflections;  // locals holding reflect(...)
    for (const Variable& v : vs)
        if (v.type == "vec3" && v.value_first != npos && find_top_level(s, v.value_first, v.value_last, "reflect") != npos)
            reflections.push_back(v.name);
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "dot") || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        if (args.size() != 2 || args[0].first != args[0].second || args[1].first != args[1].second) continue;
        const size_t x = args[0].first, y = args[1].first;
        const std::string xs(s.at(x).spelling), ys(s.at(y).spelling);
        const auto dot_of = [&](const std::string& inner) {
            b.add(s, RepairEdit::swap_variable, {Builder::replace(x, y, inner)});
        };
        // dot(n, n): one of them was meant to be another vector.
        if (xs == ys) {
            for (const Variable& v : vs)
                if (v.type == "vec3" && v.name != xs && !v.input) dot_of(fmt::format("{}, {}", xs, v.name));
            continue;
        }
        // Blinn-Phong's dot(n, h) -> Phong's dot(r, v).
        for (const auto& [n, h] : {std::pair{xs, ys}, std::pair{ys, xs}}) {
            const Variable* hv = variable(vs, h);
            const auto half = hv ? half_vector_of(s, *hv) : std::nullopt;
            if (!half) continue;
            const Variable* first = variable(vs, half->first);
            const std::string l = is_light(first) ? half->first : half->second;
            const std::string v = l == half->first ? half->second : half->first;
            for (const auto& r : reflections) dot_of(fmt::format("{}, {}", r, v));
            dot_of(fmt::format("reflect(-{}, {}), {}", l, n, v));
        }
        // Phong's dot(r, v) -> Blinn-Phong's dot(n, h), n and l from r's reflect(-l, n).
        for (const auto& [r, v] : {std::pair{xs, ys}, std::pair{ys, xs}}) {
            const Variable* rv = variable(vs, r);
            if (rv == nullptr || rv->value_first == npos || !s.is(rv->value_first, "reflect")) continue;
            const auto ra = arguments(s, rv->value_first + 1);
            if (ra.size() != 2 || !s.is(ra[0].first, "-") || ra[0].first + 1 != ra[0].second ||
                ra[1].first != ra[1].second)
                continue;
            const std::string l(s.at(ra[0].second).spelling), n(s.at(ra[1].first).spelling);
            std::string h = fmt::format("normalize({} + {})", l, v);
            for (const Variable& hv : vs)
                if (const auto half = half_vector_of(s, hv);
                    half && ((half->first == l && half->second == v) || (half->first == v && half->second == l)))
                    h = hv.name;
            dot_of(fmt::format("{}, {}", n, h));
        }
    }
}

// The derivatives of another vector: every dFdx(X)/dFdy(X) at once; and,
// where the stage takes none, a face normal for an interpolated normal.
void swap_derivatives(const Stream& s, const std::vector<Variable>& vs, Builder& b) {
    std::vector<std::string> differentiated;
    std::vector<std::pair<size_t, size_t>> spans;  // the arguments of every dFdx/dFdy
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!(s.is(i, "dFdx") || s.is(i, "dFdy")) || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        if (args.size() != 1) continue;
        spans.push_back(args[0]);
        const std::string t = s.text(args[0].first, args[0].second);
        if (std::find(differentiated.begin(), differentiated.end(), t) == differentiated.end()) differentiated.push_back(t);
    }
    for (const auto& x : differentiated)
        for (const Variable& v : vs) {
            if (v.type != "vec3" || v.name == x || !(v.input || v.value_first != npos)) continue;
            std::vector<TokenOp> ops;
            for (const auto& [a, z] : spans)
                if (s.text(a, z) == x) ops.push_back(Builder::replace(a, z, v.name));
            b.add(s, RepairEdit::swap_variable, std::move(ops));
        }
    // A face normal for an interpolated one (flat shading), where the stage takes no derivative yet.
    if (s.stage == Stage::fragment && spans.empty()) {
        for (size_t i = 0; i + 3 < s.size(); ++i) {
            if (!s.is(i, "normalize") || !s.is(i + 1, "(") || !s.ident(i + 2) || !s.is(i + 3, ")")) continue;
            const Variable* n = variable(vs, s.at(i + 2).spelling);
            if (n == nullptr || !n->input || n->type != "vec3" || !lower_has(n->name, "normal")) continue;
            for (const Variable& p : vs)
                if (p.input && p.type == "vec3" && lower_has(p.name, "pos"))
                    b.add(s, RepairEdit::swap_variable,
                          {Builder::replace(i + 2, i + 2, fmt::format("cross(dFdx({0}), dFdy({0}))", p.name))});
        }
    }
}

// `2.0 * dot(n, l) * l - n` -> `2.0 * dot(n, l) * n - l`.
void swap_reflection_formula(const Stream& s, Builder& b) {
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "dot") || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        const size_t close = s.partner(i + 1);
        if (args.size() != 2 || close == npos) continue;
        const size_t a = close + 2, z = a + 2;  // `) * a - z`
        if (!s.is(close + 1, "*") || !s.ident(a) || !s.is(a + 1, "-") || !s.ident(z) || s.is(z + 1, ".") || s.is(z + 1, "("))
            continue;
        const std::string as(s.at(a).spelling), zs(s.at(z).spelling);
        const std::string p = s.text(args[0].first, args[0].second), q = s.text(args[1].first, args[1].second);
        if (!((as == p && zs == q) || (as == q && zs == p))) continue;
        b.add(s, RepairEdit::swap_variable, {Builder::replace(a, a, zs), Builder::replace(z, z, as)});
    }
}

void swap_variables(const Stream& s, Builder& b) {
    const std::vector<Variable> vs = variables(s);
    swap_specular_vectors(s, vs, b);
    swap_derivatives(s, vs, b);
    swap_reflection_formula(s, b);
}

// The float coefficients the stage declares (kd, ks and their spellings).
std::vector<std::string> coefficients(const Stream& s, std::string_view which) {
    std::vector<std::string> out;
    for (const auto& [type, name] : declared_uniforms(s)) {
        if (type != "float") continue;
        std::string low(name);
        std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (low == which || (which == "kd" && lower_has(name, "diffuse")) || (which == "ks" && lower_has(name, "specular")))
            out.push_back(name);
    }
    return out;
}

// add_factor: kd or ks on a lit term that lacks it; ks moved out of the pow;
// the light colour on the whole output where the stage never reads it.
// remove_factor: a constant tint made white (its type kept).
void coefficient_factors(const Stream& s, Builder& b) {
    const auto kd = coefficients(s, "kd"), ks = coefficients(s, "ks");
    // `pow(ks * x, e)` -> `ks * pow(x, e)`.
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "pow") || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        if (args.size() != 2 || !s.ident(args[0].first) || !s.is(args[0].first + 1, "*")) continue;
        const std::string c(s.at(args[0].first).spelling);
        if (std::find(ks.begin(), ks.end(), c) == ks.end() && std::find(kd.begin(), kd.end(), c) == kd.end()) continue;
        b.add(s, RepairEdit::add_factor,
              {Builder::replace(i, s.partner(i + 1),
                                c + " * pow(" + s.text(args[0].first + 2, args[0].second) + ", " +
                                    s.text(args[1].first, args[1].second) + ")")});
    }
    // A lit term without its coefficient: `float I_d = clamp(dot(n, l), 0.0, 1.0);` -> `kd * clamp(...)`.
    const std::vector<Variable> vs = variables(s);
    std::vector<std::string> both = kd;
    both.insert(both.end(), ks.begin(), ks.end());
    for (const Variable& v : vs) {
        if (v.value_first == npos || v.input) continue;
        if (find_top_level(s, v.value_first, v.value_last, "dot") == npos &&
            find_top_level(s, v.value_first, v.value_last, "pow") == npos && s.text(v.value_first, v.value_last).find("dot(") == std::string::npos)
            continue;
        if (reads_any(s, v.value_first, v.value_last, both)) continue;
        const bool sum = has_top_level(s, v.value_first, v.value_last, "+") || has_top_level(s, v.value_first, v.value_last, "-") ||
                         has_top_level(s, v.value_first, v.value_last, "?");
        for (const auto& c : both)
            b.add(s, RepairEdit::add_factor,
                  {Builder::wrap(v.value_first, v.value_last, fmt::format("{} * {}", c, sum ? "(" : ""), sum ? ")" : "")});
    }
}

// The light colour on the output, where the stage declares it and never reads it.
void light_colour_on_output(const Stream& s, Builder& b) {
    std::vector<std::string> unread;
    for (const auto& [type, name] : declared_uniforms(s))
        if (type == "vec3" && lower_has(name, "light") && lower_has(name, "col") && !reads_any(s, 0, s.size() - 1, {name}))
            unread.push_back(name);
    std::vector<std::string> outs;
    for (size_t i = 0; i + 2 < s.size(); ++i)
        if ((s.is(i, "out") || s.is(i, "varying")) && s.is(i + 1, "vec3") && s.ident(i + 2)) outs.emplace_back(s.at(i + 2).spelling);
    for (const auto& lc : unread)
        for (size_t i = 0; i + 1 < s.size(); ++i) {
            size_t first = npos, last = npos;
            if (s.is(i, "vec4") && s.is(i + 1, "(") && i > 0 && s.is(i - 1, "=")) {
                const auto args = arguments(s, i + 1);
                if (args.size() == 2) first = args[0].first, last = args[0].second;
            } else if (s.ident(i) && s.is(i + 1, "=") && std::find(outs.begin(), outs.end(), s.at(i).spelling) != outs.end()) {
                const size_t end = statement_end(s, i + 2);
                if (end != npos && end > i + 2) first = i + 2, last = end - 1;
            }
            if (first == npos) continue;
            const bool primary = primary_end(s, first) == last;
            b.add(s, RepairEdit::add_factor,
                  {Builder::wrap(first, last, primary ? "" : "(", fmt::format("{} * {}", primary ? "" : ")", lc))});
        }
}

// `* vec3(1.0, 0.8, 0.6)` -> `* vec3(1.0)`: a tint dropped, the product keeps its type.
void untint(const Stream& s, Builder& b) {
    for (size_t i = 1; i + 2 < s.size(); ++i) {
        if (!s.is(i, "*") || !(s.is(i + 1, "vec3") || s.is(i + 1, "vec4")) || !s.is(i + 2, "(")) continue;
        const size_t close = s.partner(i + 2);
        bool constant = close != npos && close > i + 3;
        for (size_t k = i + 3; constant && k < close; ++k)
            constant = s.at(k).kind == TokenKind::number || s.is(k, ",");
        if (constant && s.text(i + 3, close - 1) != "1.0")
            b.add(s, RepairEdit::remove_factor, {Builder::replace(i + 3, close - 1, "1.0")});
    }
}

// clamp_dot: half-Lambert's wrap undone: `dot(n, l) * 0.5 + 0.5` and
// `0.5 * dot(n, l) + 0.5` -> `max(dot(n, l), 0.0)`.
void unwrap_half_lambert(const Stream& s, Builder& b) {
    const auto half = [&](size_t k) { return k < s.size() && s.at(k).kind == TokenKind::number && s.at(k).spelling.rfind("0.5", 0) == 0; };
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "dot") || !s.is(i + 1, "(")) continue;
        const size_t close = s.partner(i + 1);
        if (close == npos) continue;
        const std::string clamped = "max(" + s.text(i, close) + ", 0.0)";
        if (s.is(close + 1, "*") && half(close + 2) && s.is(close + 3, "+") && half(close + 4))
            b.add(s, RepairEdit::clamp_dot, {Builder::replace(i, close + 4, clamped)});
        if (i >= 2 && half(i - 2) && s.is(i - 1, "*") && s.is(close + 1, "+") && half(close + 2))
            b.add(s, RepairEdit::clamp_dot, {Builder::replace(i - 2, close + 2, clamped)});
    }
}

// alpha_one on a colour that is not built by vec4(rgb, a): `c = E;` -> `c = vec4((E).rgb, 1.0);`.
void alpha_of_sum(const Stream& s, Builder& b) {
    if (s.stage != Stage::fragment) return;
    std::vector<std::string> outs;
    for (size_t i = 0; i + 2 < s.size(); ++i)
        if (s.is(i, "out") && s.is(i + 1, "vec4") && s.ident(i + 2)) outs.emplace_back(s.at(i + 2).spelling);
    for (size_t i = 0; i + 2 < s.size(); ++i) {
        if (!s.ident(i) || !s.is(i + 1, "=") || std::find(outs.begin(), outs.end(), s.at(i).spelling) == outs.end()) continue;
        const size_t end = statement_end(s, i + 2);
        if (end == npos || end == i + 2 || (s.is(i + 2, "vec4") && s.partner(i + 3) == end - 1)) continue;
        const bool primary = primary_end(s, i + 2) == end - 1;
        b.add(s, RepairEdit::alpha_one,
              {Builder::wrap(i + 2, end - 1, primary ? "vec4(" : "vec4((", primary ? ".rgb, 1.0)" : ").rgb, 1.0)")});
    }
}

// remove_ambient where the stage declares no ambient coefficient (Lambert has
// none): a local named for the ambient term dropped from the sum it is added to.
void remove_uncoefficiented_ambient(const Stream& s, Builder& b) {
    if (!ambient_names(s).coefficient.empty()) return;
    AmbientNames a;
    for (const Variable& v : variables(s))
        if (!v.input && lower_has(v.name, "ambient")) a.reads.push_back(v.name);
    remove_ambient(s, a, b);
}

// Uniforms the stage declares but never reads are not in glslang's
// reflection: a hard-coded exponent's uniform is one of them.
void literals_to_unread_uniforms(const Stream& s, const Reflection& r, Builder& b) {
    std::vector<std::string> unread;
    for (const auto& [type, name] : declared_uniforms(s))
        if (type == "float" && !uniform_type(r, name)) unread.push_back(name);
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "pow") || !s.is(i + 1, "(")) continue;
        const auto args = arguments(s, i + 1);
        if (args.size() != 2 || args[1].first != args[1].second || s.at(args[1].first).kind != TokenKind::number) continue;
        for (const auto& u : unread) b.add(s, RepairEdit::literal_to_uniform, {Builder::replace(args[1].first, args[1].first, u)});
    }
}

// swap_uniform of kd and ks at once, every read of each: the two coefficients swapped.
void swap_coefficients(const Stream& s, Builder& b) {
    for (const auto& d : coefficients(s, "kd"))
        for (const auto& k : coefficients(s, "ks")) {
            if (!reads_any(s, 0, s.size() - 1, {d}) || !reads_any(s, 0, s.size() - 1, {k})) continue;
            std::vector<TokenOp> ops;
            for (size_t i = 0; i < s.size(); ++i)
                if (s.ident(i) && is_read(s, i) && (s.is(i, d) || s.is(i, k)))
                    ops.push_back(Builder::replace(i, i, s.is(i, d) ? k : d));
            b.add(s, RepairEdit::swap_uniform, std::move(ops));
        }
}

void edits1_candidates(const Stream& s, const Reflection& r, Builder& b) {
    swap_coefficients(s, b);
    negate_vectors(s, b);
    swap_variables(s, b);
    coefficient_factors(s, b);
    light_colour_on_output(s, b);
    untint(s, b);
    unwrap_half_lambert(s, b);
    alpha_of_sum(s, b);
    remove_uncoefficiented_ambient(s, b);
    literals_to_unread_uniforms(s, r, b);
}
// ---- end of edits1's block
// ---- Space and stage edits (issue 20, edits2): change_space and the
// inverse-transpose of an `inverse(...)`. Each generator is tied to the role
// of what it touches (a normal attribute, a position, a light or camera
// uniform, a matrix product) so that the search's renders go to edits a
// student would make; names only decide the role, never the result (every
// candidate is verified by rendering).

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): reads as 'name is one of', like a set lookup
bool lower_is(std::string_view name, std::initializer_list<std::string_view> names) {
    std::string low(name);
    std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return std::find(names.begin(), names.end(), low) != names.end();
}

// A token sequence from `from`: "?" stands for any identifier or number.
bool seq(const Stream& s, size_t from, std::initializer_list<std::string_view> tokens) {
    size_t k = from;
    for (std::string_view t : tokens) {
        if (k >= s.size()) return false;
        if (t == "?" ? !(s.ident(k) || s.at(k).kind == TokenKind::number) : !s.is(k, t)) return false;
        ++k;
    }
    return true;
}

// What a stage declares: every `TYPE name` (uniforms, inputs, outputs,
// locals; scopes are not told apart, as a student's main() rarely shadows),
// and which of them are uniforms and inputs.
struct SpaceNames {
    std::map<std::string, std::string> type;  // name -> "vec3", "mat4", ...
    std::vector<std::string> uniforms, inputs;
    std::string directional;  // the bool uniform that selects the light type, "" where none
    bool has(const std::string& name, std::string_view t) const {
        const auto it = type.find(name);
        return it != type.end() && it->second == t;
    }
};

SpaceNames space_names(const Stream& s) {
    SpaceNames n;
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.ident(i + 1) || (i > 0 && s.is(i - 1, "."))) continue;
        const std::string_view t = s.at(i).spelling;
        if (!(t == "float" || t == "bool" || t == "vec3" || t == "vec4" || t == "mat3" || t == "mat4")) continue;
        if (s.is(i + 2, "(")) continue;  // a function
        const std::string name(s.at(i + 1).spelling);
        n.type.emplace(name, std::string(t));
        size_t q = i;
        if (q > 0 && (s.is(q - 1, "highp") || s.is(q - 1, "mediump") || s.is(q - 1, "lowp"))) --q;
        if (q > 0 && (s.is(q - 1, "uniform"))) {
            n.uniforms.push_back(name);
            if (t == "bool" && n.directional.empty()) n.directional = name;
        }
        if (q > 0 && (s.is(q - 1, "in") || s.is(q - 1, "attribute") || s.is(q - 1, "varying")))
            n.inputs.push_back(name);
    }
    return n;
}

bool is_uniform(const SpaceNames& n, const std::string& name) {
    return std::find(n.uniforms.begin(), n.uniforms.end(), name) != n.uniforms.end();
}

// Matrix roles by name: the projection is never a candidate factor.
bool is_projection(std::string_view name) {
    return lower_has(name, "proj") || lower_has(name, "mvp") || lower_is(name, {"p", "pmatrix", "up", "u_p"});
}
bool is_view_matrix(std::string_view name) {
    return lower_is(name, {"v", "vmatrix", "uv", "u_v", "view"}) ||
           (lower_has(name, "view") && !lower_has(name, "model") && !is_projection(name) && !lower_has(name, "normal"));
}
bool is_light_position(std::string_view name) { return lower_has(name, "light") && lower_has(name, "pos"); }
bool is_light_direction(std::string_view name) { return lower_has(name, "light") && lower_has(name, "dir"); }
bool is_camera(std::string_view name) { return lower_has(name, "camera") || lower_has(name, "eye"); }

bool is_model_matrix(std::string_view name) {
    return lower_is(name, {"m", "mmatrix", "um", "u_m", "model", "modelmatrix", "umodel", "u_model", "umodelmatrix"});
}

// The mat4s a normal or position may be carried by: the stage's own, not the projection.
std::vector<std::string> space_matrices(const SpaceNames& n, std::string_view type) {
    std::vector<std::string> out;
    for (const auto& [name, t] : n.type)
        if (t == type && !is_projection(name)) out.push_back(name);
    // The model matrix first: a world-space lighting is the handout's.
    std::stable_partition(out.begin(), out.end(), [](const std::string& m) { return is_model_matrix(m); });
    return out;
}

// The read at i may take a factor on its left: not already the right operand
// of a product or a quotient.
bool free_on_left(const Stream& s, size_t i) { return !(i > 0 && (s.is(i - 1, "*") || s.is(i - 1, "/"))); }

// A normal attribute read untransformed -> its normal matrix times it; a
// normal carried by a matrix local that is not an inverse-transpose (the
// cofactor matrix) -> the inverse-transpose of the model matrix.
void normal_to_world(const Stream& s, const SpaceNames& n, Builder& b) {
    if (s.stage != Stage::vertex) return;
    std::vector<std::string> by;  // the normal matrices, as they are written in front of the normal
    for (const auto& m : space_matrices(n, "mat3")) by.push_back(m);
    for (const auto& m : space_matrices(n, "mat4")) by.push_back("transpose(inverse(mat3(" + m + ")))");
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(")) continue;
        const std::string name(s.at(i).spelling);
        if (!n.has(name, "vec3") || !lower_has(name, "norm") ||
            std::find(n.inputs.begin(), n.inputs.end(), name) == n.inputs.end())
            continue;
        if (free_on_left(s, i)) {
            for (const auto& m : by) b.add(s, RepairEdit::change_space, {Builder::wrap(i, i, m + " * ", "")});
            continue;
        }
        // `cofactor * vertexNormal`: a mat3 local in front of the normal.
        if (i >= 2 && s.is(i - 1, "*") && s.ident(i - 2) && n.has(std::string(s.at(i - 2).spelling), "mat3") &&
            !is_uniform(n, std::string(s.at(i - 2).spelling)) && primary_start(s, i - 2) == i - 2)
            for (const auto& m : space_matrices(n, "mat4"))
                b.add(s, RepairEdit::change_space,
                      {Builder::replace(i - 2, i - 2, "transpose(inverse(mat3(" + m + ")))")});
    }
}

// A position attribute read as it is -> the local that already holds its
// world position (`world.xyz`), or the model matrix times it.
void position_to_world(const Stream& s, const SpaceNames& n, Builder& b) {
    if (s.stage != Stage::vertex) return;
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(") || !free_on_left(s, i)) continue;
        const std::string name(s.at(i).spelling);
        if (!n.has(name, "vec3") || !lower_has(name, "pos") ||
            std::find(n.inputs.begin(), n.inputs.end(), name) == n.inputs.end())
            continue;
        if (i >= 2 && s.is(i - 1, "(") && s.is(i - 2, "vec4")) continue;  // already made homogeneous
        if (s.is(i + 1, ".") || s.is(i + 1, "[")) continue;
        // `vec4 world = M * vec4(P, 1.0);` declared before this read.
        for (size_t k = 0; k + 3 < i; ++k) {
            if (!s.is(k, "vec4") || !s.ident(k + 1) || !s.is(k + 2, "=")) continue;
            bool reads = false, product = false;
            for (size_t e = k + 3; e < s.size() && !s.is(e, ";"); ++e) {
                if (s.is(e, name)) reads = true;
                if (s.is(e, "*")) product = true;
            }
            if (reads && product)
                b.add(s, RepairEdit::change_space,
                      {Builder::replace(i, i, fmt::format("{}.xyz", s.at(k + 1).spelling))});
        }
        for (const auto& m : space_matrices(n, "mat4"))
            b.add(s, RepairEdit::change_space,
                  {Builder::replace(i, i, fmt::format("({} * vec4({}, 1.0)).xyz", m, name))});
    }
}

// The factors of the product `F1 * F2 * ... * Fk` that spans [a, b] at its top level; empty where it is not one.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a token range [a, b], first then last
std::vector<std::pair<size_t, size_t>> product_factors(const Stream& s, size_t a, size_t b) {
    std::vector<std::pair<size_t, size_t>> out;
    size_t start = a;
    for (size_t k = a; k <= b; ++k) {
        if ((s.is(k, "(") || s.is(k, "[")) && s.partner(k) != npos && s.partner(k) <= b) {
            k = s.partner(k);
            continue;
        }
        if (s.is(k, "*")) {
            if (k == start) return {};
            out.push_back({start, k - 1});
            start = k + 1;
        } else if (term_stop(s, k) || s.is(k, "/")) {
            return {};
        }
    }
    if (start > b) return {};
    out.push_back({start, b});
    return out.size() >= 2 ? out : std::vector<std::pair<size_t, size_t>>{};
}

// `(inner)tail`, built by appends (GCC 12's -Wrestrict misfires on "(" + std::string).
std::string in_parens(std::string_view inner, std::string_view tail) {
    std::string out = "(";
    out += inner;
    out += ')';
    out += tail;
    return out;
}

// A projected position read as a surface position: `V.xyz` or `V.xyz / V.w`
// where V (gl_Position or a vec4 local) was assigned `P * V * M * x` -> the
// product without its leading factors, `(M * x).xyz`, or its last factor.
void position_unprojected(const Stream& s, const SpaceNames& n, Builder& b) {
    if (s.stage != Stage::vertex) return;
    // V -> the factors of the product it was last assigned before each read.
    for (size_t i = 0; i + 2 < s.size(); ++i) {
        if (!s.ident(i) || !s.is(i + 1, ".") || !s.is(i + 2, "xyz") || !is_read(s, i)) continue;
        const std::string name(s.at(i).spelling);
        if (!(name == "gl_Position" || (n.has(name, "vec4") && !is_uniform(n, name)))) continue;
        std::vector<std::pair<size_t, size_t>> factors;
        for (size_t k = 0; k + 1 < i; ++k) {
            if (!s.is(k, name) || !s.is(k + 1, "=")) continue;
            size_t e = k + 2;
            while (e < s.size() && !s.is(e, ";")) ++e;
            if (e < s.size() && e > k + 2) factors = product_factors(s, k + 2, e - 1);
        }
        if (factors.empty()) continue;
        size_t last = i + 2;
        constexpr size_t kDivided = 6;  // `V . xyz / V . w`: the tokens after the first V
        if (seq(s, i + 3, {"/", name, ".", "w"})) last = i + kDivided;
        for (size_t f = 1; f < factors.size(); ++f) {
            const auto [a, z] = factors[f];
            std::string with;
            if (f + 1 < factors.size()) {
                with = in_parens(s.text(a, factors.back().second), ".xyz");
            } else if (s.is(a, "vec4") && s.is(a + 1, "(") && s.partner(a + 1) == z) {
                const auto args = arguments(s, a + 1);
                if (args.size() != 2) continue;
                with = s.text(args[0].first, args[0].second);
                if (args[0].first != args[0].second) with = in_parens(with, "");
            } else if (a == z && s.ident(a)) {
                with = s.text(a, z) + ".xyz";
            } else {
                with = in_parens(s.text(a, z), ".xyz");
            }
            b.add(s, RepairEdit::change_space, {Builder::replace(i, last, with)});
        }
    }
}

// The view matrix a stage declares as a uniform, "" where none.
std::string view_uniform(const SpaceNames& n) {
    for (const auto& u : n.uniforms)
        if (n.has(u, "mat4") && is_view_matrix(u)) return u;
    return "";
}

// The declaration `uniform TYPE name;` put after the stage's first uniform
// declaration, on its line (no line moves); empty where the stage has none.
std::vector<TokenOp> declaration(const Stream& s, const std::string& type, const std::string& name) {
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "uniform") || !s.span_editable(i, i)) continue;
        size_t e = i;
        while (e < s.size() && !s.is(e, ";")) ++e;
        if (e < s.size()) return {Builder::wrap(e, e, "", fmt::format(" uniform {} {};", type, name))};
    }
    return {};
}

// Moves the light uniforms to view space where the lighting is there
// (light-not-in-view-space), and undoes such a move where the rest is in
// world space (light-only-in-view-space): `(V * vec4(L, 1.0)).xyz` -> `L`,
// `mat3(V) * L` -> `L`. A light has a position and a direction, so each
// way is offered as one edit of all the light's reads (what a student does)
// and as an edit of each. `other_view`: the view matrix the other stage
// declares; a stage that lacks it gets its declaration on the line of its
// first uniform, so no line moves.
void light_space(const Stream& s, const SpaceNames& n, const std::string& other_view, bool view_lit, Builder& b) {
    std::string view = view_uniform(n);
    std::vector<TokenOp> declare;
    if (view.empty() && !other_view.empty()) {
        declare = declaration(s, "mat4", other_view);
        if (!declare.empty()) view = other_view;
    }
    std::vector<TokenOp> to_view, from_view;
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(")) continue;
        const std::string name(s.at(i).spelling);
        if (!is_uniform(n, name) || !n.has(name, "vec3")) continue;
        const bool position = is_light_position(name), direction = is_light_direction(name);
        if (!position && !direction) continue;
        // `( V * vec4 ( L , w ) ) . xyz` around the read: drop the product.
        constexpr size_t kLead = 5, kTail = 6;  // the tokens of `( V * vec4 (` before L and of `, w ) ) . xyz` after it
        if (i >= kLead && seq(s, i - kLead, {"(", "?", "*", "vec4", "(", name, ",", "?", ")", ")", ".", "xyz"})) {
            if (s.span_editable(i - kLead, i + kTail))
                from_view.push_back(Builder::replace(i - kLead, i + kTail, name));
            continue;
        }
        // `mat3(V) * L` or `V3 * L`.
        if (i >= 2 && s.is(i - 1, "*")) {
            const size_t m = primary_start(s, i - 2);
            if (m != npos && binary_left_context(s, m) &&
                ((s.is(m, "mat3") && s.is(m + 1, "(") && s.ident(m + 2) && s.partner(m + 1) == i - 2) ||
                 (m == i - 2 && n.has(std::string(s.at(m).spelling), "mat3"))) &&
                s.span_editable(m, i - 1))
                from_view.push_back(Builder::replace(m, i, name));
            continue;
        }
        if (!view_lit || view.empty() || !free_on_left(s, i) || s.is(i + 1, ".") || s.is(i + 1, "[") || !s.span_editable(i, i))
            continue;
        if (position) to_view.push_back(Builder::replace(i, i, fmt::format("({} * vec4({}, 1.0)).xyz", view, name)));
        else to_view.push_back(Builder::wrap(i, i, "mat3(" + view + ") * ", ""));
    }
    const auto offer = [&](const std::vector<TokenOp>& ops, const std::vector<TokenOp>& also) {
        const auto with = [&](std::vector<TokenOp> v) {
            v.insert(v.end(), also.begin(), also.end());  // after the reads: the fix's line is the first op's
            return v;
        };
        if (ops.size() > 1) b.add(s, RepairEdit::change_space, with(ops));
        for (const TokenOp& op : ops) b.add(s, RepairEdit::change_space, with({op}));
    };
    offer(to_view, declare);
    offer(from_view, {});
}

// The surface positions of a stage: what a uniform has subtracted from it
// (`cameraPosition - p`), and the vec3 inputs named as positions.
std::vector<std::string> surface_positions(const Stream& s, const SpaceNames& n) {
    std::vector<std::string> out;
    const auto add = [&](const std::string& p) {
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    };
    for (size_t i = 0; i + 2 < s.size(); ++i)
        if (s.ident(i) && is_uniform(n, std::string(s.at(i).spelling)) && s.is(i + 1, "-") && s.ident(i + 2) &&
            !s.is(i + 3, "(") && !s.is(i + 3, ".") && !s.is(i + 3, "[") &&
            n.has(std::string(s.at(i + 2).spelling), "vec3") && !is_uniform(n, std::string(s.at(i + 2).spelling)))
            add(std::string(s.at(i + 2).spelling));
    for (const auto& in : n.inputs)
        if (n.has(in, "vec3") && lower_has(in, "pos")) add(in);
    return out;
}

bool alone_in_expression(const Stream& s, size_t a, size_t z) {
    const auto left_ok = [&](size_t k) {
        return s.is(k, "(") || s.is(k, ",") || s.is(k, "=") || s.is(k, "?") || s.is(k, ":") || s.is(k, "return");
    };
    const auto right_ok = [&](size_t k) { return s.is(k, ")") || s.is(k, ",") || s.is(k, ";") || s.is(k, ":"); };
    return a > 0 && left_ok(a - 1) && right_ok(z + 1);
}

struct LightNames {
    std::vector<std::string> positions, cameras, directions;
};

LightNames light_names(const Stream& s, const SpaceNames& n) {
    LightNames l;
    l.positions = surface_positions(s, n);
    for (const auto& u : n.uniforms) {
        if (!n.has(u, "vec3")) continue;
        if (is_camera(u)) l.cameras.push_back(u);
        if (is_light_direction(u)) l.directions.push_back(u);
    }
    return l;
}

// The light's position and direction used as each other:
// `normalize(lightPosition)` -> `normalize(lightPosition - p)`;
// `lp - p` where lp holds the direction -> `c ? lightDirection : lp - p`;
// `(c ? lightDirection : lightPosition) - p` -> `(c ? lightDirection : lightPosition - p)`.
void light_points_and_directions(const Stream& s, const SpaceNames& n, Builder& b) {
    const LightNames names = light_names(s, n);
    const auto& positions = names.positions;
    const auto& directions = names.directions;
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(")) continue;
        const std::string name(s.at(i).spelling);
        // A light position alone where a light vector belongs.
        if (is_uniform(n, name) && n.has(name, "vec3") && is_light_position(name) && !s.is(i + 1, "-") &&
            !(i > 0 && (s.is(i - 1, "-") || s.is(i - 1, "*") || s.is(i - 1, "."))) && !s.is(i + 1, ".") &&
            !s.is(i + 1, "*") && i >= 2 && s.is(i - 1, "(") && s.is(i - 2, "normalize"))
            for (const auto& p : positions) b.add(s, RepairEdit::change_space, {Builder::wrap(i, i, "", " - " + p)});
        // A direction taken as a point: `A - p` where A holds the light direction.
        const size_t re = s.is(i + 1, "-") && s.ident(i + 2) ? primary_end(s, i + 2) : npos;
        const std::string right = re == npos ? "" : std::string(s.at(i + 2).spelling);
        const bool surface = re != npos && !s.is(i + 3, "(") && !is_uniform(n, right) &&
                             (n.has(right, "vec3") || n.has(right, "vec4")) && !s.is(re + 1, "*") &&
                             !s.is(re + 1, "/") && !s.is(re + 1, ".");
        if (!n.directional.empty() && !directions.empty() && surface && n.has(name, "vec3") && !is_uniform(n, name)) {
            bool holds_direction = false;  // `A = ... lightDirection ...;` somewhere in the stage
            for (size_t k = 0; k + 1 < s.size(); ++k) {
                if (!s.is(k, name) || !s.is(k + 1, "=")) continue;
                for (size_t e = k + 2; e < s.size() && !s.is(e, ";"); ++e)
                    if (s.ident(e) && std::find(directions.begin(), directions.end(), std::string(s.at(e).spelling)) !=
                                          directions.end())
                        holds_direction = true;
            }
            const std::string choice = n.directional + " ? " + directions.front() + " : " + s.text(i, re);
            if (holds_direction)
                b.add(s, RepairEdit::change_space,
                      {Builder::replace(i, re, alone_in_expression(s, i, re) ? choice : in_parens(choice, ""))});
        }
        // `(c ? lightDirection : lightPosition) - p` -> `(c ? lightDirection : lightPosition - p)`.
        if (s.is(i, n.directional) && i > 0 && s.is(i - 1, "(") && s.is(i + 1, "?") && s.partner(i - 1) != npos &&
            !directions.empty()) {
            const size_t close = s.partner(i - 1);
            const size_t pe = s.is(close + 1, "-") && s.ident(close + 2) ? primary_end(s, close + 2) : npos;
            const std::string p = pe == npos ? "" : std::string(s.at(close + 2).spelling);
            if (pe != npos && !is_uniform(n, p) && (n.has(p, "vec3") || n.has(p, "vec4")) && !s.is(pe + 1, "*") &&
                !s.is(pe + 1, "/") && !s.is(pe + 1, ".") && reads_any(s, i, close, directions))
                b.add(s, RepairEdit::change_space,
                      {Builder::replace(i - 1, pe,
                                        in_parens(s.text(i, close - 1) + " - " + s.text(close + 2, pe), ""))});
        }
    }
}

// The camera: at the origin (`normalize(-p)` -> `normalize(cameraPosition - p)`),
// and back for a view-space lighting; the view matrix's translation taken for it.
void camera_edits(const Stream& s, const SpaceNames& n, const std::string& other_camera, bool view_lit, Builder& b) {
    const std::vector<std::string> cameras = light_names(s, n).cameras;
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(")) continue;
        const std::string name(s.at(i).spelling);
        // A camera position minus a surface position -> the surface position negated (view space), and back.
        if (view_lit && is_uniform(n, name) && std::find(cameras.begin(), cameras.end(), name) != cameras.end() &&
            s.is(i + 1, "-") && s.ident(i + 2) && !s.is(i + 3, "(") && !s.is(i + 3, ".") && !s.is(i + 3, "[") &&
            alone_in_expression(s, i, i + 2)) {
            std::string negated = "-";  // appended: GCC 12's -Wrestrict misfires on "-" + std::string
            negated += s.at(i + 2).spelling;
            b.add(s, RepairEdit::change_space, {Builder::replace(i, i + 2, negated)});
        }
        if (i > 0 && s.is(i - 1, "-") && (i < 2 || primary_start(s, i - 2) == npos) && n.has(name, "vec3") &&
            !is_uniform(n, name) && !s.is(i + 1, ".") && !s.is(i + 1, "[") && alone_in_expression(s, i - 1, i))
            for (const auto& c : cameras)
                b.add(s, RepairEdit::change_space, {Builder::replace(i - 1, i - 1, c + " - ")});
        // The view matrix's translation taken for the camera; a stage that
        // declares no camera position gets its declaration.
        constexpr size_t kColumn = 5;  // `M [ 3 ] . xyz`: the tokens after M
        if (n.has(name, "mat4") && seq(s, i + 1, {"[", "?", "]", ".", "xyz"})) {
            const size_t first = i > 0 && s.is(i - 1, "-") && (i < 2 || primary_start(s, i - 2) == npos) ? i - 1 : i;
            for (const auto& c : cameras) b.add(s, RepairEdit::change_space, {Builder::replace(first, i + kColumn, c)});
            if (cameras.empty()) {
                std::vector<TokenOp> ops{Builder::replace(first, i + kColumn, other_camera)};
                const std::vector<TokenOp> declare = declaration(s, "vec3", other_camera);
                ops.insert(ops.end(), declare.begin(), declare.end());
                if (declare.size() == 1) b.add(s, RepairEdit::change_space, ops);
            }
        }
    }
}

void matrix_locals_to_model(const Stream& s, const SpaceNames& n, Builder& b) {
    for (size_t i = 0; i < s.size(); ++i) {
        if (!s.ident(i) || !is_read(s, i) || s.is(i + 1, "(")) continue;
        const std::string name(s.at(i).spelling);
        // The normal matrix of a matrix local (`modelView`) where the model matrix belongs.
        if (n.has(name, "mat4") && !is_uniform(n, name) && i >= 2 && s.is(i - 1, "(") &&
            (s.is(i - 2, "inverse") || s.is(i - 2, "mat3")))
            for (const auto& m : space_matrices(n, "mat4"))
                if (is_uniform(n, m) && m != name && is_model_matrix(m))
                    b.add(s, RepairEdit::change_space, {Builder::replace(i, i, m)});
    }
}

// `inverse(M) * n` without the transpose -> `transpose(inverse(M)) * n`.
void inverses_transposed(const Stream& s, Builder& b) {
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        if (!s.is(i, "inverse") || !s.is(i + 1, "(") || s.partner(i + 1) == npos) continue;
        if (i >= 2 && s.is(i - 1, "(") && s.is(i - 2, "transpose")) continue;
        b.add(s, RepairEdit::inverse_transpose_normal, {Builder::wrap(i, s.partner(i + 1), "transpose(", ")")});
    }
}

// Whether some of the pair's lighting may be in view space: a value other
// than gl_Position is computed from the view matrix (or a model-view matrix,
// or a local made from one), or the fragment stage declares the view matrix
// without reading it. Only then are a light moved to view space and a camera taken
// at the origin offered: a world-space pair would pay their renders for nothing.
bool view_space_in_pair(const ShaderPair& student) {
    for (const Stage stage : {Stage::vertex, Stage::fragment}) {
        const TokenizedSource src = tokenize_glsl(student[stage].text);
        const Stream s = make_stream(stage, src);
        const SpaceNames n = space_names(s);
        std::vector<std::string> view;
        for (const auto& [name, t] : n.type)
            if (t == "mat4" && (is_view_matrix(name) || lower_has(name, "view")) && !is_projection(name)) view.push_back(name);
        // three.js declares viewMatrix for the fragment stage: declared there and unread, it says the student meant to use it.
        if (stage == Stage::fragment && !view_uniform(n).empty() && !reads_any(s, 0, s.size() - 1, {view_uniform(n)}))
            return true;
        for (size_t k = 0; k + 1 < s.size(); ++k) {
            if (!s.ident(k) || !s.is(k + 1, "=") || s.is(k, "gl_Position")) continue;
            size_t e = k + 2;
            while (e < s.size() && !s.is(e, ";")) ++e;
            bool transforms = false;  // by a view matrix, not a read of its column (`vMatrix[3]`)
            for (size_t r = k + 2; r < e; ++r)
                if (s.ident(r) && !s.is(r + 1, "[") && std::find(view.begin(), view.end(), s.at(r).spelling) != view.end())
                    transforms = true;
            if (stage != Stage::vertex || !transforms) continue;
            const std::string name(s.at(k).spelling);
            if (n.has(name, "mat4") && !is_projection(name)) view.push_back(name);  // `mat4 modelView = vMatrix * mMatrix;`
            else if (n.has(name, "vec3") || n.has(name, "vec4")) return true;
        }
    }
    return false;
}

void space_edits(const Stream& s, const ShaderPair& student, Builder& b) {
    const SpaceNames n = space_names(s);
    const Stage other = s.stage == Stage::vertex ? Stage::fragment : Stage::vertex;
    const TokenizedSource other_src = tokenize_glsl(student[other].text);
    const std::string other_view = view_uniform(space_names(make_stream(other, other_src)));
    inverses_transposed(s, b);
    normal_to_world(s, n, b);
    position_to_world(s, n, b);
    position_unprojected(s, n, b);
    const bool view_lit = view_space_in_pair(student);
    light_space(s, n, view_lit ? other_view : "", view_lit, b);
    // The camera uniform's name: the other stage's, else the one the task binds by default (scene/semantics.cpp).
    std::string other_camera = "cameraPosition";
    const SpaceNames other_names = space_names(make_stream(other, other_src));
    for (const auto& u : other_names.uniforms)
        if (other_names.has(u, "vec3") && is_camera(u)) other_camera = u;
    light_points_and_directions(s, n, b);
    camera_edits(s, n, other_camera, view_lit, b);
    matrix_locals_to_model(s, n, b);
}
// ---- end of the space and stage edits

}  // namespace

std::vector<CandidateEdit> repair_candidates(const ShaderPair& student, const Reflection& reflection) {
    Builder b;
    // The ambient term is added only where neither stage reads its coefficient.
    bool ambient_read = false;
    for (const Stage stage : {Stage::fragment, Stage::vertex}) {
        const TokenizedSource src = tokenize_glsl(student[stage].text);
        const Stream s = make_stream(stage, src);
        const AmbientNames a = ambient_names(s);
        if (!a.coefficient.empty()) ambient_read = ambient_read || reads_any(s, 0, s.size() - 1, {a.coefficient});
    }
    for (const Stage stage : {Stage::fragment, Stage::vertex}) {
        const TokenizedSource src = tokenize_glsl(student[stage].text);
        const Stream s = make_stream(stage, src);
        const AmbientNames ambient = ambient_names(s);
        edits1_candidates(s, reflection, b);
        remove_ambient(s, ambient, b);
        if (!ambient_read) add_ambient(s, ambient, b);
        normalize_reads(s, b);
        reflect_edits(s, b);
        reverse_differences(s, reflection, b);
        clamp_dots(s, b);
        swap_uniforms(s, reflection, b);
        literals_to_uniforms(s, reflection, b);
        factors(s, reflection, b);
        inverse_transposes(s, reflection, b);
        alpha_and_gamma(s, b);
        space_edits(s, student, b);  // edits2's block
    }
    return std::move(b.out);
}

ShaderPair apply_edits(const ShaderPair& student, const std::vector<const CandidateEdit*>& edits) {
    ShaderPair out = student;
    for (const Stage stage : {Stage::vertex, Stage::fragment}) {
        const std::string& text = student[stage].text;
        const TokenizedSource src = tokenize_glsl(text);
        SourceRewriter rw(text);
        for (const CandidateEdit* e : edits) {
            if (e->stage != stage) continue;
            for (const TokenOp& op : e->ops) {
                const Token& a = src.tokens.at(op.first);
                const Token& z = src.tokens.at(op.last);
                if (op.replace && op.with.empty()) {
                    // A dropped factor takes the blank between it and its neighbour on the same line.
                    size_t from = a.offset, to = z.end();
                    if ((a.is("*") || a.is("+")) && op.first > 0 && src.tokens[op.first - 1].line == a.line)
                        from = src.tokens[op.first - 1].end();
                    else if (op.last + 1 < src.tokens.size() && src.tokens[op.last + 1].line == z.line && !z.spliced)
                        to = src.tokens[op.last + 1].offset;
                    rw.erase(from, to);
                } else if (op.replace) {
                    rw.erase(a.offset, z.end());
                    if (!op.with.empty()) rw.insert_before(a, op.with);
                } else {
                    rw.wrap(a, z, op.before, op.after);
                }
            }
        }
        if (rw.empty()) continue;
        (stage == Stage::vertex ? out.vertex : out.fragment).text = rw.result();
    }
    return out;
}

namespace {
std::string trimmed(std::string_view line) {
    const size_t a = line.find_first_not_of(" \t");
    if (a == std::string_view::npos) return "";
    const size_t z = line.find_last_not_of(" \t");
    return std::string(line.substr(a, z - a + 1));
}
}  // namespace

EditPlace place_of(const CandidateEdit& e, const ShaderPair& student, const ShaderPair& repaired) {
    return places_of(e, student, repaired).front();
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): as place_of, the student's pair then the repaired one
std::vector<EditPlace> places_of(const CandidateEdit& e, const ShaderPair& student, const ShaderPair& repaired) {
    const std::string& before = student[e.stage].text;
    const std::string& after = repaired[e.stage].text;
    const TokenizedSource src = tokenize_glsl(before);
    const LineIndex before_lines(before), after_lines(after);
    std::vector<EditPlace> out;
    for (const TokenOp& op : e.ops) {
        const Token& first = src.tokens.at(op.first);
        if (std::any_of(out.begin(), out.end(), [&](const EditPlace& p) { return p.line == first.line; })) continue;
        out.push_back({first.line, first.column, trimmed(before_lines.line(first.line)), trimmed(after_lines.line(first.line))});
    }
    return out;
}

}  // namespace glint
