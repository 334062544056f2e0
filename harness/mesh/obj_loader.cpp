#include "mesh/obj_loader.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "mesh/obj_validate.hpp"
#include "util/error.hpp"
#include "util/input_limits.hpp"

namespace glint {

Mesh parse_obj(const std::string& text, const std::string& name) {
    validate_obj_text(text, name);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // Materials are irrelevant to lighting checks: no .mtl text, and the
    // warnings about missing materials say nothing glint uses.
    if (!reader.ParseFromString(text, "", config))
        throw InputError(fmt::format("{}: cannot load OBJ: {}", name, reader.Error()));
    // validate_obj_text catches every face tinyobjloader would drop with a
    // warning; should one slip through, it is still an input error.
    for (const char* dropped : {"invalid vertex index", "Degenerated face"})
        if (reader.Warning().find(dropped) != std::string::npos)
            throw InputError(fmt::format("{}: malformed OBJ: {}", name, reader.Warning()));
    const auto& attrib = reader.GetAttrib();
    Mesh mesh;
    mesh.name = std::filesystem::path(name).filename().string();
    const auto in_range = [&](int index, size_t count, size_t stride) {
        return index >= 0 && size_t(index) < count / stride;
    };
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
                if (!in_range(idx.vertex_index, attrib.vertices.size(), 3) ||
                    (use_normals && !in_range(idx.normal_index, attrib.normals.size(), 3)) ||
                    (use_uvs && !in_range(idx.texcoord_index, attrib.texcoords.size(), 2)))
                    throw InputError(fmt::format("{}: a face index is out of range", name));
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
    if (mesh.indices.empty()) throw InputError(fmt::format("{}: OBJ file has no faces", name));
    return mesh;
}

Mesh load_obj(const std::filesystem::path& path) {
    return parse_obj(read_capped_file(path, kMaxObjBytes, "OBJ file"), path.string());
}

}  // namespace glint
