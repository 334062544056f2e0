#pragma once
// A mesh as a case file names it, and the one place that turns that name into
// geometry. Equal specs give the same shared Mesh, so the GL side uploads each
// mesh once per process.
#include <filesystem>
#include <memory>
#include <string>

#include "mesh/mesh.hpp"

namespace glint {

enum class MeshKind { sphere, cube, plane, torus, obj };

struct MeshSpec {
    MeshKind kind = MeshKind::sphere;
    int segments = 32;      // sphere, torus
    int rings = 16;         // sphere
    int sides = 16;         // torus
    int subdivisions = 1;   // cube, plane
    double major_radius = 1.0, minor_radius = 0.4;  // torus
    std::string file;       // obj: a file name looked up in the mesh directory, or a bundled file's path
    bool bundled = false;   // obj: `file` came as "./..." or "../..." relative to the case file: glint ships it
    std::string declared_at;  // obj: "CASE:LINE" of mesh.file, for messages; empty when no case file names it

    bool needs_mesh_dir() const { return kind == MeshKind::obj && !bundled; }

    std::string key() const;
};

// Throws InputError when an OBJ file is not found in `mesh_dir`.
std::shared_ptr<const Mesh> build_mesh(const MeshSpec& spec, const std::filesystem::path& mesh_dir);

}  // namespace glint
