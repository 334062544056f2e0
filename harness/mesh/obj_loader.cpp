#include "mesh/obj_loader.hpp"

#include <map>
#include <tuple>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "util/error.hpp"

namespace glint {

Mesh load_obj(const std::filesystem::path& path) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = "";  // materials are irrelevant to lighting checks
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path.string(), config))
        throw InputError(fmt::format("{}: cannot load OBJ: {}", path.string(), reader.Error()));

    const auto& attrib = reader.GetAttrib();
    Mesh mesh;
    mesh.name = path.filename().string();
    // A vertex is one distinct (v, vt, vn) triple, as ShaderLabWeb's loader keys them.
    std::map<std::tuple<int, int, int>, uint32_t> vertex_of;
    bool any_normal = false, any_uv = false, all_normal = true, all_uv = true;
    for (const auto& shape : reader.GetShapes()) {
        for (const auto& idx : shape.mesh.indices) {
            any_normal |= idx.normal_index >= 0;
            all_normal &= idx.normal_index >= 0;
            any_uv |= idx.texcoord_index >= 0;
            all_uv &= idx.texcoord_index >= 0;
        }
    }
    const bool use_normals = any_normal && all_normal;
    const bool use_uvs = any_uv && all_uv;
    for (const auto& shape : reader.GetShapes()) {
        for (const auto& idx : shape.mesh.indices) {
            const auto key = std::make_tuple(idx.vertex_index, use_uvs ? idx.texcoord_index : -1,
                                             use_normals ? idx.normal_index : -1);
            auto [it, inserted] = vertex_of.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
            if (inserted) {
                const size_t v = 3 * static_cast<size_t>(idx.vertex_index);
                mesh.positions.push_back({attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]});
                if (use_normals) {
                    const size_t n = 3 * static_cast<size_t>(idx.normal_index);
                    mesh.normals.push_back({attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]});
                }
                if (use_uvs) {
                    const size_t t = 2 * static_cast<size_t>(idx.texcoord_index);
                    mesh.uvs.push_back({attrib.texcoords[t], attrib.texcoords[t + 1]});
                }
            }
            mesh.indices.push_back(it->second);
        }
    }
    if (mesh.indices.empty()) throw InputError(fmt::format("{}: OBJ file has no faces", path.string()));
    return mesh;
}

}  // namespace glint
