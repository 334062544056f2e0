#pragma once
#include <filesystem>
#include <string>

#include "mesh/mesh.hpp"

namespace glint {

// Loads a Wavefront OBJ through tinyobjloader: positions, normals and texture
// coordinates as stored (never recomputed or renormalised, as in ShaderLabWeb),
// polygons fanned into triangles. Throws InputError on an unreadable file, one
// over kMaxObjBytes, or a face index that is zero, malformed or out of range
// (naming the file and line).
Mesh load_obj(const std::filesystem::path& path);

// The same from the file's text; `name` names it in messages.
Mesh parse_obj(const std::string& text, const std::string& name);

}  // namespace glint
