#pragma once
// The shader sanitizer's verdict (shader/sanitizer.hpp): which undefined
// operations of the student's own shader decide a judged pixel.
//
// A pixel counts for a site when (1) the instrumented render flags the site
// there (the fragment, or a vertex of its triangle, met the domain error);
// (2) the reference judges the pixel (compare/'s PixelStatus::judged: it meets
// no undefined operation of its own there and is well conditioned); and (3) the
// value decides it: the pair rendered twice more with the undefined results
// replaced by two results an implementation might give (shader/sanitizer.hpp:
// pow(-0.5, s) as 0.5^s or 0, log2(0) as log2(1e-30) or -1e30) shows values
// more than twice the tolerance apart, so at least one of those two
// implementations would fail the pixel. A pow(negative, n) whose result is
// clamped away or multiplied by 0 changes nothing and does not count, nor does
// exp2(s * log2(0)), which every such implementation makes 0. The
// replacement applies to every site at once, so a pixel that differs counts
// for each site flagged there.
#include <string>
#include <vector>

#include "compare/image_compare.hpp"
#include "shader/sanitizer.hpp"
#include "util/image.hpp"

namespace glint {

struct SanitizerFinding {
    std::string operation;  // sanitizer_op_name: "pow", "normalize", ..., "nan-or-inf-output"
    std::string file;       // the student's file
    int line = 0;           // the student's line (0: the stage's output check)
    size_t pixels = 0;      // flagged pixels
    size_t decided = 0;     // of those, judged pixels the undefined value decides
};

// The same three renders' raw outputs (the instrumented pair's own, with
// undefined results 0, with them 1) and the flags; empty `resolved_*` when no
// flag was set (nothing to decide).
struct SanitizerRenders {
    Image<uint32_t> fragment_flags, vertex_flags;
    FloatImage resolved_zero, resolved_one;
};

std::vector<SanitizerFinding> sanitizer_findings(const InstrumentedPair& instrumented, const SanitizerRenders& renders,
                                                 const Image<PixelStatus>& status, double tolerance_lsb);

// "pow(x, y) with x < 0, or x = 0 and y <= 0 (shader.vert:33) decides 1234 px: undefined in GLSL, so
// a browser or GPU may show them otherwise — clamp the dot product before pow, as the handout hints"
std::string sanitizer_verdict_text(const SanitizerFinding& f);
// The change that removes the operation's undefined case, in a student's words.
std::string sanitizer_advice(const std::string& operation);

}  // namespace glint
