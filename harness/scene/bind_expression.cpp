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

namespace {

// The shape a product has so far: a scalar, a vecN or an NxN matrix.
struct Shape {
    int size = 1;
    bool matrix = false;
};

int dimension(const Shape& s) { return s.matrix ? (s.size == 9 ? 3 : 4) : s.size; }

std::string shape_name(const Shape& s) {
    if (s.matrix) return fmt::format("mat{}", dimension(s));
    return s.size == 1 ? "float" : fmt::format("vec{}", s.size);
}

// The product (or quotient) of `a` and the factor `b`, or why there is none.
std::optional<Shape> combine(const Shape& a, const Shape& b, bool divide, std::string& why, bool& transforms_point) {
    transforms_point = false;
    if (divide) {
        if (b.size == 1) return a;
        if (a.size == 1 && !b.matrix) return b;  // 1/v: each component's reciprocal
        if (!a.matrix && !b.matrix && a.size == b.size) return a;
        why = fmt::format("a {} divided by a {}: divide by a float, or a vector by a vector of its size",
                          shape_name(a), shape_name(b));
        return std::nullopt;
    }
    if (a.size == 1) return b;
    if (b.size == 1) return a;
    if (!a.matrix && !b.matrix) {
        if (a.size == b.size) return a;
        why = fmt::format("a {} times a {}: vector factors must have one size", shape_name(a), shape_name(b));
        return std::nullopt;
    }
    if (!a.matrix) {
        why = fmt::format("a {} times a {}: write the matrix first (it multiplies column vectors)", shape_name(a),
                          shape_name(b));
        return std::nullopt;
    }
    const int n = dimension(a);
    if (b.matrix && dimension(b) == n) return a;
    if (!b.matrix && b.size == n) return b;
    if (!b.matrix && n == 4 && b.size == 3) {
        transforms_point = true;
        return Shape{4, false};
    }
    why = fmt::format("a {} times a {}: the sizes do not match", shape_name(a), shape_name(b));
    return std::nullopt;
}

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
    Shape shape;
    double constant = 1.0;
    bool divide = false;
    while (true) {
        Factor f;
        f.divide = divide;
        const size_t start = p.pos();
        if (std::isdigit(static_cast<unsigned char>(p.peek())) || p.peek() == '.') {
            const auto n = p.number();
            if (!n) p.fail(start, "expected a number");
            if (divide && *n == 0.0) p.fail(start, "division by zero");
            f.number = *n;
            // The numbers' product is known now; the scene's values multiply it
            // later and are checked when the uniform is evaluated.
            constant = divide ? constant / *n : constant * *n;
            if (std::fabs(constant) > double(std::numeric_limits<float>::max()))
                p.fail(start, fmt::format("the product of the numbers so far is {:g}, beyond a 32-bit float "
                                          "(at most 3.4e38)", constant));
        } else if (name_start(p.peek()) || p.peek() == '"' || p.peek() == '\'') {
            const auto [at, name] = p.name();
            f.semantic = find_semantic(name);
            if (!f.semantic || f.semantic->kind != SemanticKind::uniform)
                p.fail(at, fmt::format("\"{}\" is not a uniform semantic", name));
            f.size = vector_size(f.semantic->type);
            if (f.semantic->type == GlslType::mat3 || f.semantic->type == GlslType::mat4) {
                f.matrix = true;
                f.size = f.semantic->type == GlslType::mat3 ? 9 : 16;
            }
            if (f.size == 0)
                p.fail(at, fmt::format("\"{}\" is a {}; an expression multiplies floats, vectors and matrices", name,
                                       glsl_type_name(f.semantic->type)));
            p.skip_spaces();
            if (p.peek() == '.') {
                if (f.matrix) p.fail(p.pos(), fmt::format("\"{}\" is a matrix: it has no components to pick", name));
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
        std::string why;
        bool transforms_point = false;
        const std::optional<Shape> next = combine(shape, Shape{f.size, f.matrix}, f.divide, why, transforms_point);
        if (!next) p.fail(start, why);
        if (transforms_point) {
            // Its w says whether the matrix's translation moves it.
            const std::optional<double> w =
                f.semantic && f.components.empty() ? glint::vec4_w(*f.semantic) : std::nullopt;
            if (!w)
                p.fail(start, "a mat4 times a vec3 that is neither a position (w = 1) nor a direction (w = 0): "
                              "only a semantic's whole vec3 has a known w");
            f.w = *w;
            e.transformed_point_ = true;
        }
        shape = *next;
        e.factors_.push_back(f);
        p.skip_spaces();
        if (p.at_end()) break;
        if (p.peek() != '*' && p.peek() != '/') p.fail(p.pos(), "expected '*', '/' or the end");
        divide = p.peek() == '/';
        p.advance();
        p.skip_spaces();
    }
    e.size_ = shape.size;
    e.matrix_ = shape.matrix;
    return e;
}

std::vector<const Semantic*> BindExpression::semantics() const {
    std::vector<const Semantic*> out;
    for (const auto& f : factors_)
        if (f.semantic) out.push_back(f.semantic);
    return out;
}

std::optional<double> BindExpression::vec4_w() const {
    if (size_ != 3 || matrix_) return std::nullopt;
    std::optional<double> w;
    for (const auto& f : factors_) {
        if (f.size == 1 || f.matrix) continue;  // a scalar scales, a mat3 turns: neither changes what the vector is
        const std::optional<double> fw = f.components.empty() ? glint::vec4_w(*f.semantic) : std::nullopt;
        if (!fw || (w && *w != *fw)) return std::nullopt;
        w = fw;
    }
    return w;
}

namespace {

using Numbers = std::vector<double>;

// Column-major n x n matrix (as GL and glm store it) times a vector or a matrix.
Numbers matrix_product(const Numbers& m, const Numbers& b, bool b_is_matrix) {
    const size_t n = m.size() == 9 ? 3 : 4;
    const size_t columns = b_is_matrix ? n : 1;
    Numbers out(n * columns, 0.0);
    for (size_t c = 0; c < columns; ++c)
        for (size_t r = 0; r < n; ++r)
            for (size_t k = 0; k < n; ++k) out[c * n + r] += m[k * n + r] * b[c * n + k];
    return out;
}

}  // namespace

std::optional<std::vector<double>> BindExpression::evaluate(const Scene& scene) const {
    Numbers acc{negated_ ? -1.0 : 1.0};
    bool acc_matrix = false;
    for (const auto& f : factors_) {
        Numbers v{f.number};
        if (f.semantic) {
            const std::optional<Value> value = f.semantic->evaluate(scene);
            if (!value) return std::nullopt;
            v = value->data;
            if (!f.components.empty()) {
                Numbers picked;
                for (int i : f.components) picked.push_back(v[size_t(i)]);
                v = picked;
            }
        }
        if (f.divide) {
            Numbers out = acc.size() >= v.size() ? acc : Numbers(v.size(), acc[0]);
            for (size_t i = 0; i < out.size(); ++i) out[i] /= v.size() == 1 ? v[0] : v[i];
            acc = std::move(out);
            continue;
        }
        if (acc_matrix && v.size() > 1) {
            if (!f.matrix && v.size() == 3 && acc.size() == 16) v.push_back(f.w);
            acc = matrix_product(acc, v, f.matrix);
            acc_matrix = f.matrix;
            continue;
        }
        if (acc.size() == 1 && v.size() > 1) {
            Numbers out = v;
            for (double& x : out) x *= acc[0];
            acc = std::move(out);
            acc_matrix = f.matrix;
            continue;
        }
        for (size_t i = 0; i < acc.size(); ++i) acc[i] *= v.size() == 1 ? v[0] : v[i];
    }
    return acc;
}

}  // namespace glint
