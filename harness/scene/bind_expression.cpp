#include "scene/bind_expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "util/error.hpp"
#include "util/printable.hpp"

namespace glint {
namespace {

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)); }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == ' ' || c == '?' || c == '_'; }

int vector_size(GlslType t) {
    switch (t) {
        case GlslType::float_: return 1;
        case GlslType::vec2: return 2;
        case GlslType::vec3: return 3;
        case GlslType::vec4: return 4;
        default: return 0;
    }
}

int component_index(char c) {
    switch (c) {
        case 'x': case 'r': return 0;
        case 'y': case 'g': return 1;
        case 'z': case 'b': return 2;
        case 'w': case 'a': return 3;
        default: return -1;
    }
}

class Parser {
public:
    Parser(std::string_view text, std::string_view label) : text_(text), label_(label) {}

    // The expression is shown escaped (a NUL would end the message before the
    // caret, an ESC would reach the terminal), with the caret and the column
    // counted in what is shown.
    [[noreturn]] void fail(size_t at, const std::string& what) const {
        const size_t column = printable_columns(text_, at);
        throw InputError(fmt::format("{}: {} (at column {})\n    {}\n    {}^", printable(label_), what, column + 1,
                                     printable(text_), std::string(column, ' ')));
    }
    void skip_spaces() {
        while (pos_ < text_.size() && text_[pos_] == ' ') ++pos_;
    }
    bool at_end() const { return pos_ >= text_.size(); }
    char peek() const { return at_end() ? '\0' : text_[pos_]; }
    size_t pos() const { return pos_; }
    void advance() { ++pos_; }

    // A semantic's name, quoted or not; returns its start and the name.
    std::pair<size_t, std::string> name() {
        const size_t start = pos_;
        if (peek() == '"' || peek() == '\'') {
            const char quote = peek();
            const size_t close = text_.find(quote, pos_ + 1);
            if (close == std::string_view::npos) fail(start, "unterminated quote");
            pos_ = close + 1;
            return {start + 1, std::string(text_.substr(start + 1, close - start - 1))};
        }
        while (!at_end() && name_char(peek())) ++pos_;
        std::string n(text_.substr(start, pos_ - start));
        while (!n.empty() && n.back() == ' ') n.pop_back();
        return {start, n};
    }

    std::optional<double> number() {
        double d = 0.0;
        const char* begin = text_.data() + pos_;
        auto [ptr, ec] = std::from_chars(begin, text_.data() + text_.size(), d);
        if (ec == std::errc::result_out_of_range) fail(pos_, "a number beyond a 32-bit float (at most 3.4e38)");
        if (ec != std::errc() || ptr == begin) return std::nullopt;
        // GL hands the shader fp32: a number past FLT_MAX would arrive as infinity.
        if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()))
            fail(pos_, fmt::format("{:g} is beyond a 32-bit float (at most 3.4e38)", d));
        pos_ += size_t(ptr - begin);
        return d;
    }

private:
    std::string_view text_;
    std::string_view label_;
    size_t pos_ = 0;
};

}  // namespace

BindExpression BindExpression::parse(std::string_view text, std::string_view label) {
    BindExpression e;
    e.text_ = std::string(text);
    Parser p(text, label);
    p.skip_spaces();
    if (p.peek() == '-') {
        e.negated_ = true;
        p.advance();
        p.skip_spaces();
    }
    int vector = 1;
    double constant = 1.0;
    while (true) {
        Factor f;
        const size_t start = p.pos();
        if (std::isdigit(static_cast<unsigned char>(p.peek())) || p.peek() == '.') {
            const auto n = p.number();
            if (!n) p.fail(start, "expected a number");
            f.number = *n;
            // The numbers' product is known now; the scene's values multiply it
            // later and are checked when the uniform is evaluated.
            constant *= *n;
            if (std::fabs(constant) > double(std::numeric_limits<float>::max()))
                p.fail(start, fmt::format("the product of the numbers so far is {:g}, beyond a 32-bit float "
                                          "(at most 3.4e38)", constant));
        } else if (name_start(p.peek()) || p.peek() == '"' || p.peek() == '\'') {
            const auto [at, name] = p.name();
            f.semantic = find_semantic(name);
            if (!f.semantic || f.semantic->kind != SemanticKind::uniform)
                p.fail(at, fmt::format("\"{}\" is not a uniform semantic", name));
            f.size = vector_size(f.semantic->type);
            if (f.size == 0)
                p.fail(at, fmt::format("\"{}\" is a {}; an expression multiplies floats and vectors", name,
                                       glsl_type_name(f.semantic->type)));
            p.skip_spaces();
            if (p.peek() == '.') {
                p.advance();
                p.skip_spaces();
                const size_t swizzle = p.pos();
                while (!p.at_end() && std::isalpha(static_cast<unsigned char>(p.peek()))) {
                    const int i = component_index(p.peek());
                    if (i < 0 || i >= f.size)
                        p.fail(p.pos(), fmt::format("\"{}\" ({}) has no component {}", f.semantic->name,
                                                    glsl_type_name(f.semantic->type), p.peek()));
                    f.components.push_back(i);
                    p.advance();
                }
                if (f.components.empty() || f.components.size() > 4)
                    p.fail(swizzle, "expected one to four components (xyzw or rgba)");
                f.size = int(f.components.size());
            }
        } else {
            p.fail(start, p.at_end() ? "expected a semantic or a number after this" : "expected a semantic or a number");
        }
        if (f.size > 1) {
            if (vector > 1 && f.size != vector)
                p.fail(start, fmt::format("a vec{} times a vec{}: vector factors must have one size", vector, f.size));
            vector = f.size;
        }
        e.factors_.push_back(f);
        p.skip_spaces();
        if (p.at_end()) break;
        if (p.peek() != '*') p.fail(p.pos(), "expected '*' or the end");
        p.advance();
        p.skip_spaces();
    }
    e.size_ = vector;
    return e;
}

std::vector<const Semantic*> BindExpression::semantics() const {
    std::vector<const Semantic*> out;
    for (const auto& f : factors_)
        if (f.semantic) out.push_back(f.semantic);
    return out;
}

std::optional<double> BindExpression::vec4_w() const {
    std::optional<double> w;
    for (const auto& f : factors_) {
        if (f.size == 1) continue;
        const std::optional<double> fw = f.components.empty() ? glint::vec4_w(*f.semantic) : std::nullopt;
        if (!fw || (w && *w != *fw)) return std::nullopt;
        w = fw;
    }
    return w;
}

std::optional<std::vector<double>> BindExpression::evaluate(const Scene& scene) const {
    std::vector<double> out(size_t(size_), negated_ ? -1.0 : 1.0);
    for (const auto& f : factors_) {
        std::vector<double> v{f.number};
        if (f.semantic) {
            const std::optional<Value> value = f.semantic->evaluate(scene);
            if (!value) return std::nullopt;
            v = value->data;
            if (!f.components.empty()) {
                std::vector<double> picked;
                for (int i : f.components) picked.push_back(v[size_t(i)]);
                v = picked;
            }
        }
        for (size_t i = 0; i < out.size(); ++i) out[i] *= v.size() == 1 ? v[0] : v[i];
    }
    return out;
}

}  // namespace glint
