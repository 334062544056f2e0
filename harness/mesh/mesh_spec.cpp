#include "mesh/mesh_spec.hpp"

#include <map>
#include <system_error>

#include <fmt/format.h>

#include "mesh/obj_loader.hpp"
#include "mesh/procedural.hpp"
#include "util/error.hpp"

namespace glint {

std::string MeshSpec::key() const {
    switch (kind) {
        case MeshKind::sphere: return fmt::format("sphere:{}:{}", segments, rings);
        case MeshKind::cube: return fmt::format("cube:{}", subdivisions);
        case MeshKind::plane: return fmt::format("plane:{}", subdivisions);
        case MeshKind::torus: return fmt::format("torus:{}:{}:{}:{}", segments, sides, major_radius, minor_radius);
        case MeshKind::obj: return "obj:" + file;
    }
    return "?";
}

std::shared_ptr<const Mesh> build_mesh(const MeshSpec& spec, const std::filesystem::path& mesh_dir) {
    static std::map<std::string, std::shared_ptr<const Mesh>> cache;
    const std::filesystem::path obj_path = spec.bundled ? std::filesystem::path(spec.file) : mesh_dir / spec.file;
    const std::string key = spec.kind == MeshKind::obj ? "obj:" + obj_path.string() : spec.key();
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    std::shared_ptr<const Mesh> mesh;
    switch (spec.kind) {
        case MeshKind::sphere: mesh = std::make_shared<Mesh>(make_sphere(spec.segments, spec.rings)); break;
        case MeshKind::cube: mesh = std::make_shared<Mesh>(make_cube(spec.subdivisions)); break;
        case MeshKind::plane: mesh = std::make_shared<Mesh>(make_plane(spec.subdivisions)); break;
        case MeshKind::torus:
            mesh = std::make_shared<Mesh>(make_torus(spec.segments, spec.sides, spec.major_radius, spec.minor_radius));
            break;
        case MeshKind::obj: {
            if (spec.needs_mesh_dir() && mesh_dir.empty())
                throw InputError(fmt::format("mesh {} is an OBJ file: say where it is with --meshes DIR", spec.file));
            const std::string where = spec.declared_at.empty() ? "" : spec.declared_at + ": mesh.file: ";
            std::error_code ec;  // a name too long to look up is the input's fault, not glint's
            const bool exists = std::filesystem::exists(obj_path, ec);
            if (ec) throw InputError(fmt::format("{}{}: cannot look for the OBJ mesh: {}", where, obj_path.string(), ec.message()));
            if (!exists) {
                throw InputError(spec.bundled ? fmt::format("{}{}: bundled OBJ mesh not found", where, obj_path.string())
                                              : fmt::format("{}{}: OBJ mesh not found (from --meshes {})", where,
                                                            obj_path.string(), mesh_dir.string()));
            }
            mesh = std::make_shared<Mesh>(load_obj(obj_path));
            break;
        }
    }
    cache.emplace(key, mesh);
    return mesh;
}

}  // namespace glint
