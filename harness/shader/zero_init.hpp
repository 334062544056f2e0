#pragma once
// Zero-initialisation as WebGL does it. ANGLE, which runs every WebGL shader in
// Chromium, compiles WebGL shaders with initializeUninitializedLocals (locals
// and globals without an initialiser start at zero) and initOutputVariables
// (every output of a vertex or fragment stage is set to zero at the start of
// main); Mesa's llvmpipe leaves them undefined, and its optimiser may drop a
// term that is accumulated into one (`diffuse = diffuse + ...`). By default
// glint hands the driver the shader with those zeros written in
// (`--zero-init browser`); `--zero-init as-written` hands it over as it is.
// Sources: docs/conventions.md, "Variables nobody initialised".
//
// The rewrite goes through shader/source_rewriter.hpp (no line is added or
// removed) and initialises every candidate, whether or not it is read first:
// a zero initialiser on a variable that is always written first changes
// nothing. The warning is narrower: only where a token-level data flow is sure
// that the first thing the shader does with the variable is read it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shader/shader_source.hpp"

namespace glint {

enum class ZeroInitMode { browser, as_written };
std::optional<ZeroInitMode> parse_zero_init_mode(std::string_view name);  // "browser", "as-written"
std::string_view zero_init_mode_name(ZeroInitMode mode);

enum class ZeroInitKind { local, global, output };

// A variable a browser starts at zero: a local or global declared without an
// initialiser (scalars, vectors, matrices; not arrays or structs), or a
// stage output (`out`, or `varying` in an ES 1.00 vertex shader).
struct ZeroInitCandidate {
    std::string name;
    std::string type;       // its type's spelling ("vec3")
    ZeroInitKind kind = ZeroInitKind::local;
    int declared_line = 0;  // in the text analysed
    // What the shader certainly does first with it, when the flow is sure:
    // read it (read_line: where), or never touch it at all (an output only).
    bool read_before_written = false;
    bool never_written = false;
    int read_line = 0;
};

std::vector<ZeroInitCandidate> zero_init_candidates(const std::string& text, Stage stage);

// The text with every candidate given its zero: `= T(0)` after a local's or
// global's name, `name = T(0);` after main's `{` for an output. Line numbers
// unchanged. Without a `main` body, outputs are left as they are.
std::string zero_initialise(const std::string& text, Stage stage);

// One warning line per candidate the shader certainly reads before writing
// (or, an output, never writes), naming variable and the student's line:
// "`diffuse` is read before it is written (gouraud.vert:33): browsers start it
// at 0, other GPUs may not — initialise it".
std::vector<std::string> zero_init_warnings(const ShaderFile& file, Stage stage);

}  // namespace glint
