#include "mesh/procedural.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

// Appends an n x n grid spanning origin + [0,1]*u + [0,1]*v with a constant normal.
void add_grid(Mesh& mesh, glm::dvec3 origin, glm::dvec3 u, glm::dvec3 v, glm::dvec3 normal, int n) {
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            const double s = double(i) / n, t = double(j) / n;
            mesh.positions.push_back(origin + s * u + t * v);
            mesh.normals.push_back(normal);
            mesh.uvs.push_back({s, t});
        }
    }
    const auto row = static_cast<uint32_t>(n + 1);
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const uint32_t a = base + j * row + i, b = a + 1, c = a + row, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, d, c, a});
        }
    }
}

}  // namespace

Mesh make_sphere(int segments, int rings) {
    Mesh mesh;
    mesh.name = fmt::format("sphere({}x{})", segments, rings);
    for (int j = 0; j <= rings; ++j) {
        const double theta = kPi * j / rings;  // 0 at the north pole (+y)
        for (int i = 0; i <= segments; ++i) {
            const double phi = 2.0 * kPi * i / segments;
            // Seam vertices are duplicated (i == 0 and i == segments) so that UVs stay continuous.
            const glm::dvec3 p{std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
            mesh.positions.push_back(p);
            mesh.normals.push_back(p);
            mesh.uvs.push_back({double(i) / segments, 1.0 - double(j) / rings});
        }
    }
    const auto row = static_cast<uint32_t>(segments + 1);
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            const uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            // a-b on the upper ring, c-d below; skip the degenerate triangle at each pole.
            if (j != 0) mesh.indices.insert(mesh.indices.end(), {a, c, b});
            if (j != rings - 1) mesh.indices.insert(mesh.indices.end(), {b, c, d});
        }
    }
    return mesh;
}

Mesh make_cube(int n) {
    Mesh mesh;
    mesh.name = n == 1 ? "cube" : fmt::format("cube({})", n);
    const glm::dvec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
    // Each face: origin corner, two edge vectors (u x v points outwards), normal.
    add_grid(mesh, {-1, -1, 1}, 2.0 * X, 2.0 * Y, Z, n);     // +z
    add_grid(mesh, {1, -1, -1}, -2.0 * X, 2.0 * Y, -Z, n);   // -z
    add_grid(mesh, {1, -1, 1}, -2.0 * Z, 2.0 * Y, X, n);     // +x
    add_grid(mesh, {-1, -1, -1}, 2.0 * Z, 2.0 * Y, -X, n);   // -x
    add_grid(mesh, {-1, 1, 1}, 2.0 * X, -2.0 * Z, Y, n);     // +y
    add_grid(mesh, {-1, -1, -1}, 2.0 * X, 2.0 * Z, -Y, n);   // -y
    return mesh;
}

Mesh make_plane(int n) {
    Mesh mesh;
    mesh.name = n == 1 ? "plane" : fmt::format("plane({})", n);
    add_grid(mesh, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, n);
    return mesh;
}

Mesh make_torus(int segments, int sides, double R, double r) {
    Mesh mesh;
    mesh.name = fmt::format("torus({}x{})", segments, sides);
    for (int j = 0; j <= segments; ++j) {
        const double phi = 2.0 * kPi * j / segments;  // around the y axis
        const glm::dvec3 centre{R * std::cos(phi), 0, -R * std::sin(phi)};
        const glm::dvec3 outward = glm::normalize(centre);
        for (int i = 0; i <= sides; ++i) {
            const double theta = 2.0 * kPi * i / sides;  // around the tube
            const glm::dvec3 n = std::cos(theta) * outward + std::sin(theta) * glm::dvec3{0, 1, 0};
            mesh.positions.push_back(centre + r * n);
            mesh.normals.push_back(n);
            mesh.uvs.push_back({double(j) / segments, double(i) / sides});
        }
    }
    const auto row = static_cast<uint32_t>(sides + 1);
    for (int j = 0; j < segments; ++j) {
        for (int i = 0; i < sides; ++i) {
            const uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, d, d, b, a});
        }
    }
    return mesh;
}

}  // namespace glint
