#pragma once
// Hints on compile errors, in words a student acts on. glslang reports a
// missing ';' at the next line's first token ("'vec3' : syntax error"), so
// the line it names is not the one to fix; and a fragment shader given where
// the vertex shader goes fails with errors that never say so. A hint is only
// added where the text shows it: "may", never a second error.
#include <functional>
#include <string>
#include <vector>

#include "shader/shader_source.hpp"

namespace glint {

// The line of the first error glslang reports for a stage's text; 0 when it compiles.
using FirstErrorLine = std::function<int(const std::string& text)>;

// For a syntax error of `file` at the first token of its line whose
// previous token ends a line that does not end in ';', '{', '}' or ',':
// hint "line N may be missing a ';'" (N the student's line), when the text
// with a ';' put there (through the token rewriter) no longer fails at that
// line. glslang's message names no token (`'' : syntax error`), so only the
// reparse tells a missing ';' from an error in the middle of the line. The
// first syntax error only: one reparse per stage. None in a file with #line
// (its reported numbers are not places in the text).
void add_missing_semicolon_hints(std::vector<Diagnostic>& diagnostics, const ShaderFile& file,
                                 const FirstErrorLine& first_error_line);

// Whether a shader's text uses what only a fragment shader may (gl_FragCoord,
// gl_FragColor, discard, dFdx, ...), or what only a vertex shader may
// (gl_Position, gl_VertexID, `attribute`, an `in` named like a vertex attribute).
bool looks_like_fragment_shader(const ShaderFile& file);
bool looks_like_vertex_shader(const ShaderFile& file);

// When the pair is rejected and the vertex file looks like a fragment shader
// and the fragment file like a vertex shader: the first error gets the hint
// "the files look swapped: ..." (once, replacing any other hint).
void add_swapped_files_hint(std::vector<Diagnostic>& diagnostics, const ShaderPair& pair);

}  // namespace glint
