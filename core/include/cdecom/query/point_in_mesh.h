#pragma once
// Containment of a point in the solid bounded by a closed triangle mesh (design note §5 "Closed
// objects"). Precondition for all three: analyze_topology(mesh).closed(). A point on the surface
// may go either way; callers that count touching as collision must test the surface first.
#include "cdecom/bvh/object_bvh.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

// Generalised winding number: Σ solid angles / 4π (van Oosterom–Strackee); 1 inside and 0
// outside a closed outward-oriented mesh (−1 inside an inward one), O(n).
double winding_number(const Vec3& p, const TriangleMesh& mesh);

// |winding number| ≥ 1/2, so orientation does not matter.
bool point_in_closed_mesh(const Vec3& p, const TriangleMesh& mesh);

// Parity of a ray through the BVH, O(log n) typically. A ray that passes too close to an edge,
// a vertex or a face plane is ambiguous and another fixed direction is tried; if all are
// ambiguous the winding number over the tree's triangles decides.
bool point_in_closed_mesh(const Vec3& p, const ObjectBVH& bvh);

}  // namespace cdecom
