#pragma once
// A line-by-line check of an OBJ file's text before tinyobjloader sees it.
// tinyobjloader only warns about a face index past the end of its arrays (and
// glint would then read past them), reads a zero index as an error without a
// line, and takes "1x" or 99999999999 through atoi. Everything glint draws
// from is checked here so that a broken upload is an input error that names
// the file and the line, never a crash or a silently wrong mesh.
#include <string>
#include <string_view>

namespace glint {

// Throws InputError "NAME:LINE: ..." on the first face index that is zero,
// malformed or out of range, a face with fewer than three vertices, a vertex
// value that is not a finite float, or a NUL byte.
void validate_obj_text(std::string_view text, const std::string& name);

}  // namespace glint
