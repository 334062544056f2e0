#pragma once
// An indexed triangle mesh in object space, the way ShaderLabWeb feeds it to
// the vertex shader: positions, optional normals, optional texture coordinates.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint {

struct Mesh {
    std::string name;                     // for reports: "sphere(16x8)", "teapot.obj"
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;      // empty, or one per position
    std::vector<glm::dvec2> uvs;          // empty, or one per position
    std::vector<uint32_t> indices;        // three per triangle, CCW seen from outside

    size_t vertex_count() const { return positions.size(); }
    size_t triangle_count() const { return indices.size() / 3; }
    bool has_normals() const { return !normals.empty(); }
    bool has_uvs() const { return !uvs.empty(); }
};

}  // namespace glint
