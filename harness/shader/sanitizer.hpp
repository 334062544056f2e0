#pragma once
// The shader sanitizer's instrumentation: the student's own pair, rewritten
// (shader/source_rewriter.hpp, lines unchanged) so that a second render records
// per fragment which operations GLSL ES 3.00 leaves undefined it met, and where.
//
// Each call of pow, normalize, inversesqrt, sqrt, log and log2 inside a
// function body becomes a call of a generated helper (`glint_pow(x, y, 5u)`)
// that sets bit 5 of a global flag word when its arguments are outside the
// function's domain and returns the original result — or, when the uniform
// `glint_resolve` is 1 or 2, one of two results an implementation might give
// instead (pow: |x|^y or 0; sqrt: sqrt(|x|) or 0; log: log(|x|) or -1e30, ...):
// rendering both shows whether the undefined value decides a pixel. Bits name call sites
// (a site table maps each bit to its operation and the student's line); the
// last bit of each stage is "NaN or Inf reached an output". The student's
// `main` is renamed and called from a generated `main` that, after it, checks
// the outputs and hands the flags on:
// - vertex: a site's bit becomes a component of two smooth vec4 varyings
//   (1 at a vertex that met it, 0 elsewhere), so a fragment sees a site when
//   any vertex of its triangle met it (the interpolated value is > 0 inside);
//   that caps the vertex stage at 7 sites and the output check;
// - fragment: `layout(location = 1) out uvec4 glint_sanitizer` holds the
//   fragment's flags (x) and the vertex sites its triangle met (y); the
//   student's output gets `layout(location = 0)` when it has none (two outputs
//   need locations).
// Division: the divisor of `/` and `/=` becomes `glint_divisor(b, 5u)`, which
// sets the bit when a component of b is 0.0 and returns b (or, resolved,
// 1e-30 or 1e30 in its zero components: the quotient as a huge number with the
// dividend's sign, or as about 0). Without a parse the divisor is only wrapped
// when its extent is certain from the tokens: after `/`, one identifier with
// member, index and call suffixes, or one parenthesised group (with suffixes);
// after `/=`, everything up to the statement's `;`. A divisor without an
// identifier (a literal, `(2.0 * 3.0)`, `float(3)`) and any division in a
// `const` declaration (a call is no constant expression) are left alone; an
// int, uint or matrix divisor goes through a pass-through overload that never
// sets the bit (its type is unknown to the tokens; it costs a bit). Only GLSL ES 3.00 pairs are instrumented
// (ES 1.00 has neither uint nor a second output; desktop GLSL has double
// overloads); for others `ok` is false and `why_not` says so.
#include <cstdint>
#include <string>
#include <vector>

#include "shader/shader_source.hpp"

namespace glint {

enum class SanitizerOp : uint8_t {
    pow_undefined,        // pow(x, y): x < 0, or x = 0 and y <= 0
    normalize_zero,       // normalize(v): v = 0
    inversesqrt_domain,   // inversesqrt(x): x <= 0
    sqrt_negative,        // sqrt(x): x < 0
    log_domain,           // log(x), log2(x): x <= 0
    division_by_zero,     // a / b, a /= b: a component of the float divisor b is 0
    nan_or_inf_output,    // an output (or gl_Position) holds NaN or Inf
};

// "pow(x, y) with x < 0, or x = 0 and y <= 0", ...
std::string sanitizer_op_words(SanitizerOp op);
// "pow", "normalize", ..., "NaN or Inf in an output": what the text names.
std::string sanitizer_op_name(SanitizerOp op);

struct SanitizerSite {
    SanitizerOp op = SanitizerOp::pow_undefined;
    Stage stage = Stage::fragment;
    int bit = 0;     // in the fragment's x (fragment stage) or y (vertex stage) flag word
    int line = 0;    // the student's line (the prelude's lines subtracted); 0 for the output check
};

constexpr int kFragmentSiteBits = 31;  // bit 31 of x: NaN/Inf reached a fragment output
constexpr int kVertexSiteBits = 7;     // bit 7 of y: NaN/Inf reached a vertex output
constexpr int kOutputBitFragment = 31;
constexpr int kOutputBitVertex = 7;

struct InstrumentedPair {
    bool ok = false;
    std::string why_not;  // when not ok
    ShaderPair pair;      // the instrumented texts (names and preludes kept)
    std::vector<SanitizerSite> sites;
    size_t uninstrumented = 0;  // call sites past a stage's bits, left as written
};

// `pair` as the driver would get it (convention prelude in, precision and
// zero-initialisation already applied): each stage's own text is instrumented.
InstrumentedPair instrument_for_sanitizer(const ShaderPair& pair);

// The sites a fragment's two flag words name.
std::vector<const SanitizerSite*> sites_of(const InstrumentedPair& p, uint32_t fragment_flags, uint32_t vertex_flags);

}  // namespace glint
