// mesh/procedural.hpp and mesh/obj_loader.hpp: index validity, unit normals,
// outward counter-clockwise winding, and OBJ data kept as stored.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "mesh/obj_loader.hpp"
#include "mesh/procedural.hpp"
#include "test_support.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

using test::near3;

// The invariants every built-in mesh promises.
void expect_well_formed(const Mesh& mesh) {
    ASSERT_GT(mesh.indices.size(), 0u) << mesh.name;
    ASSERT_EQ(mesh.indices.size() % 3, 0u) << mesh.name;
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
    for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size()) << mesh.name;
    for (const auto& n : mesh.normals) ASSERT_NEAR(glm::length(n), 1.0, 1e-12) << mesh.name;
    size_t non_degenerate = 0;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const uint32_t ia = mesh.indices[3 * t], ib = mesh.indices[3 * t + 1], ic = mesh.indices[3 * t + 2];
        const glm::dvec3 &a = mesh.positions[ia], &b = mesh.positions[ib], &c = mesh.positions[ic];
        const glm::dvec3 face = glm::cross(b - a, c - a);
        if (glm::length(face) < 1e-12) continue;
        ++non_degenerate;
        const glm::dvec3 outward = mesh.normals[ia] + mesh.normals[ib] + mesh.normals[ic];
        EXPECT_GT(glm::dot(face, outward), 0.0) << mesh.name << " triangle " << t << " winds clockwise";
    }
    EXPECT_GT(non_degenerate, 0u) << mesh.name;
}

TEST(ProceduralMesh, SphereIsWellFormed) {
    for (auto [segments, rings] : {std::pair{3, 2}, std::pair{8, 4}, std::pair{32, 16}}) {
        SCOPED_TRACE(testing::Message() << segments << "x" << rings);
        const Mesh m = make_sphere(segments, rings);
        expect_well_formed(m);
        // The pole rows contribute one triangle per segment, the others two.
        EXPECT_EQ(m.triangle_count(), size_t(2 * segments * (rings - 1)));
        for (const auto& p : m.positions) EXPECT_NEAR(glm::length(p), 1.0, 1e-12);
    }
}

TEST(ProceduralMesh, CubeIsWellFormed) {
    for (int n : {1, 3}) {
        SCOPED_TRACE(n);
        const Mesh m = make_cube(n);
        expect_well_formed(m);
        EXPECT_EQ(m.triangle_count(), size_t(6 * 2 * n * n));
        for (const auto& p : m.positions)
            EXPECT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0, 1e-12);
    }
}

TEST(ProceduralMesh, CubeHas24VerticesAtOneSubdivision) {
    const Mesh m = make_cube(1);
    EXPECT_EQ(m.vertex_count(), 24u);
    EXPECT_EQ(m.triangle_count(), 12u);
    // Per-face normals: each of the six axis directions on exactly four vertices.
    for (glm::dvec3 axis : {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0),
                            glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1)})
        EXPECT_EQ(std::count(m.normals.begin(), m.normals.end(), axis), 4);
}

TEST(ProceduralMesh, PlaneFacesPlusZ) {
    for (int n : {1, 4}) {
        SCOPED_TRACE(n);
        const Mesh m = make_plane(n);
        expect_well_formed(m);
        EXPECT_EQ(m.triangle_count(), size_t(2 * n * n));
        EXPECT_EQ(m.vertex_count(), size_t((n + 1) * (n + 1)));
        for (const auto& nrm : m.normals) EXPECT_TRUE(near3(nrm, {0.0, 0.0, 1.0}, 0.0));
        for (const auto& p : m.positions) {
            EXPECT_EQ(p.z, 0.0);
            EXPECT_LE(std::abs(p.x), 1.0);
            EXPECT_LE(std::abs(p.y), 1.0);
        }
    }
}

TEST(ProceduralMesh, TorusIsWellFormed) {
    for (auto [segments, sides] : {std::pair{3, 3}, std::pair{24, 12}}) {
        SCOPED_TRACE(testing::Message() << segments << "x" << sides);
        const Mesh m = make_torus(segments, sides, 1.0, 0.4);
        expect_well_formed(m);
        EXPECT_EQ(m.triangle_count(), size_t(2 * segments * sides));
        // Every point lies at distance r = 0.4 from the tube's centre circle of radius R = 1 in y = 0.
        for (const auto& p : m.positions) {
            const double ring = std::sqrt(p.x * p.x + p.z * p.z) - 1.0;
            EXPECT_NEAR(std::sqrt(ring * ring + p.y * p.y), 0.4, 1e-12);
        }
    }
}

// The corner of the stored quad at `position`, for checking the loader's vertices.
struct Corner {
    glm::dvec3 position, normal;
    glm::dvec2 uv;
};

TEST(ObjLoader, QuadWithUvsAndNormals) {
    test::ScratchDir dir;
    const auto path = dir.write("quad.obj",
                                "# a unit quad in z = 0.5, tilted normals to show they are kept as stored\n"
                                "v 0 0 0.5\nv 2 0 0.5\nv 2 1 0.5\nv 0 1 0.5\n"
                                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                "vn 0 0 1\nvn 0 0 2\nvn 0.6 0 0.8\nvn 0 0.6 0.8\n"
                                "f 1/1/1 2/2/2 3/3/3 4/4/4\n");
    const Mesh m = load_obj(path);
    EXPECT_EQ(m.name, "quad.obj");
    ASSERT_EQ(m.triangle_count(), 2u);
    ASSERT_EQ(m.vertex_count(), 4u);
    ASSERT_TRUE(m.has_normals());
    ASSERT_TRUE(m.has_uvs());
    const Corner corners[] = {{{0, 0, 0.5}, {0, 0, 1}, {0, 0}},
                              {{2, 0, 0.5}, {0, 0, 2}, {1, 0}},  // not renormalised
                              {{2, 1, 0.5}, {0.6, 0, 0.8}, {1, 1}},
                              {{0, 1, 0.5}, {0, 0.6, 0.8}, {0, 1}}};
    for (const Corner& c : corners) {
        const auto it = std::find(m.positions.begin(), m.positions.end(), c.position);
        ASSERT_NE(it, m.positions.end());
        const size_t i = size_t(it - m.positions.begin());
        EXPECT_TRUE(near3(m.normals[i], c.normal, 1e-6));  // OBJ data passes through float
        EXPECT_NEAR(m.uvs[i].x, c.uv.x, 1e-6);
        EXPECT_NEAR(m.uvs[i].y, c.uv.y, 1e-6);
    }
    double area = 0.0;
    for (size_t t = 0; t < 2; ++t) {
        const glm::dvec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]],
                         &c = m.positions[m.indices[3 * t + 2]];
        const glm::dvec3 face = glm::cross(b - a, c - a);
        EXPECT_GT(face.z, 0.0) << "the fan keeps the face's counter-clockwise order";
        area += 0.5 * glm::length(face);
    }
    EXPECT_NEAR(area, 2.0, 1e-12);  // the two triangles tile the 2 x 1 quad
}

TEST(ObjLoader, FileWithoutNormals) {
    test::ScratchDir dir;
    const auto path = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4\nf 1 4 3\n");
    const Mesh m = load_obj(path);
    EXPECT_EQ(m.triangle_count(), 2u);
    EXPECT_EQ(m.vertex_count(), 4u);  // shared corners are one vertex
    EXPECT_FALSE(m.has_normals());
    EXPECT_FALSE(m.has_uvs());
    EXPECT_TRUE(near3(m.positions[m.indices[2]], {1.0, 1.0, 0.0}));
    for (uint32_t i : m.indices) EXPECT_LT(i, m.vertex_count());
}

TEST(ObjLoader, MissingFileThrowsInputError) {
    test::ScratchDir dir;
    EXPECT_THROW(load_obj(dir.path() / "does-not-exist.obj"), InputError);
}

}  // namespace
}  // namespace glint
