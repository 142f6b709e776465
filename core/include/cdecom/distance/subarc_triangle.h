#pragma once
// The exact kernel: distance between a sub-arc backbone (rational quadratic Bézier, |θℓ| ≤ π/2)
// and a closed triangle, by the candidate set (A)–(E) of design note §4.1, roots by §4.2, the
// degenerate cases of §4.3. Straight sub-arcs (κ = 0) go through the same code.
#include <limits>

#include "cdecom/kinematics/subarc.h"

namespace cdecom {

struct SubArcTriangleResult {
  double distance = 0;      // ≥ 0; 0 when the backbone pierces or touches the triangle
  double lambda = 0;        // Bézier parameter of the closest backbone point
  Vec3 on_arc = Vec3::Zero();
  Vec3 on_triangle = Vec3::Zero();
};

// Inputs: a sub-arc as built by make_subarcs (bend |θℓ| ≤ π/2, ℓ > 0) and the triangle's vertices
// (any orientation; zero-area triangles are allowed and treated as segments, §4.3).
// Output: the exact backbone–triangle distance (round-model collision ⇔ distance ≤ arc.w) and a
// closest pair: on_arc = B(lambda) on the backbone, on_triangle on the closed triangle, with
// |on_arc − on_triangle| = distance up to rounding. Allocation-free; returns early on a crossing.
// (Inline, so that profiles count kernel calls once: it is the cut form below with no cut.)
SubArcTriangleResult distance_subarc_triangle(const SubArc& arc, const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                              double upper, bool first_below);
inline SubArcTriangleResult distance_subarc_triangle(const SubArc& arc, const Vec3& v0, const Vec3& v1,
                                                     const Vec3& v2) {
  return distance_subarc_triangle(arc, v0, v1, v2, std::numeric_limits<double>::infinity(), false);
}

// The cut form: the same when only distances ≤ `upper` matter (the caller's bound: w + ε for a boolean, the best
// clearance so far + w for a distance). Candidates whose lower bound exceeds `upper` are skipped.
// If the distance d is ≤ upper: with first_below false the result is exactly the one above (same
// candidates, same order); with first_below true it is some candidate pair at distance ≤ upper,
// returned as soon as one is found. If d > upper: the result's distance is > upper (+inf when no
// candidate was evaluated below the cut; the pair is then unset). upper ≥ 0 (or +inf).

}  // namespace cdecom
