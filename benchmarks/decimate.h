#pragma once
// Edge-collapse decimation (CGAL Surface_mesh_simplification, Lindstrom-Turk cost and placement)
// of a closed triangle mesh to about `target_triangles`, for the object-resolution sweep. CGAL
// stays in decimate.cpp.
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom::harness {

// Throws std::runtime_error when the mesh is not a valid closed polygon mesh for CGAL.
TriangleMesh decimate(const TriangleMesh& mesh, int target_triangles);

}  // namespace cdecom::harness
