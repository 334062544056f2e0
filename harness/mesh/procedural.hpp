#pragma once
// Built-in meshes. Each takes its tessellation as a parameter so that sweeps and
// cases can vary it; every triangle winds counter-clockwise seen from outside.
#include "mesh/mesh.hpp"

namespace glint {

// Unit-radius UV sphere with smooth normals: `segments` around the y axis,
// `rings` from pole to pole. Poles are shared per segment, as in most UV spheres.
Mesh make_sphere(int segments, int rings);

// Cube spanning [-1,1]^3 with per-face normals (24 vertices), like ShaderLabWeb's cube.
// `subdivisions` splits each face into an n x n grid.
Mesh make_cube(int subdivisions = 1);

// Plane in z = 0 spanning [-1,1]^2 facing +z (ShaderLabWeb's "quad"), as an n x n grid.
Mesh make_plane(int subdivisions = 1);

// Torus around the y axis with major radius R and minor radius r.
Mesh make_torus(int segments, int sides, double major_radius = 1.0, double minor_radius = 0.4);

}  // namespace glint
