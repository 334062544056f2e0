#pragma once
#include <filesystem>

#include "mesh/mesh.hpp"

namespace glint {

// Loads a Wavefront OBJ through tinyobjloader: positions, normals and texture
// coordinates as stored (never recomputed or renormalised, as in ShaderLabWeb),
// polygons fanned into triangles. Throws InputError on an unreadable file.
Mesh load_obj(const std::filesystem::path& path);

}  // namespace glint
