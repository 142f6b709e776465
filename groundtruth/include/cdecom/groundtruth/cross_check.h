#pragma once
// The independent cross-check of design note §5, which does not use (I1) nor CGAL: a triangular
// lattice on every mesh triangle (covering radius ρ ≤ g/√3, since no point of a triangle is
// farther than (longest edge)/√3 from its nearest vertex) and the exact point-to-solid distance of
// §2 at each sample. With D = min over samples, dist(M, S) ∈ [max(0, D − ρ), D]. For a closed
// object, containment of p_0 is decided by core's winding number (not CGAL's ray cast).
#include <cstddef>

#include "cdecom/arm.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

struct CrossCheckResult {
  Verdict verdict = Verdict::unresolved;  // collide if D = 0 or contained; free if D > ρ
  double lo = 0, hi = 0;                  // bracket of the separation
  double rho = 0;                         // covering radius used
  bool contained = false;
  std::size_t samples = 0;
};

// O(area / g²) point queries: for small meshes and tests. Validates the arm (InputError).
CrossCheckResult cross_check_surface_sampling(const TriangleMesh& object, bool closed, const Arm& arm, CapModel caps,
                                              double g);

}  // namespace cdecom
