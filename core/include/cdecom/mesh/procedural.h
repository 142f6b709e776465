#pragma once
// Closed procedural objects with known geometry, for tests and scenes. Every mesh returned here is
// closed and consistently oriented with outward normals (counter-clockwise seen from outside).
#include <cstdint>

#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

// Axis-aligned box [lo, hi]: 8 vertices, 12 triangles.
TriangleMesh make_box(const Vec3& lo, const Vec3& hi);

// Sphere with all vertices on the exact sphere (so the mesh is inscribed): `slices` around z,
// `stacks` from pole to pole; 2*slices*(stacks-1) triangles. Needs slices >= 3, stacks >= 2.
TriangleMesh make_sphere(const Vec3& centre, double radius, int slices, int stacks);

// Sphere with about `triangles` triangles (at least 12), choosing slices = 2 * stacks.
TriangleMesh make_sphere_with_triangles(const Vec3& centre, double radius, int triangles);

// Closed cylinder along z from z0 to z1, vertices on the exact surface, `segments` around
// (>= 3): 4*segments triangles (fan caps).
TriangleMesh make_cylinder(const Vec3& base_centre, double radius, double height, int segments);

// `count` disjoint axis-aligned boxes inside [lo, hi], one per cell of a grid, each with a random
// size and offset inside its cell (seeded, reproducible). Disjoint so the union is a closed solid.
TriangleMesh make_box_clutter(const Vec3& lo, const Vec3& hi, int count, std::uint64_t seed);

// Appends b's triangles to a (the result is closed if both are closed and disjoint).
void append(TriangleMesh& a, const TriangleMesh& b);

}  // namespace cdecom
