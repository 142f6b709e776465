#pragma once
// The exact kernel: distance between a sub-arc backbone (rational quadratic Bézier, |θℓ| ≤ π/2)
// and a closed triangle, by the candidate set (A)–(E) of design note §4.1, roots by §4.2, the
// degenerate cases of §4.3. Straight sub-arcs (κ = 0) go through the same code.
#include "cdecom/kinematics/subarc.h"

namespace cdecom {

struct SubArcTriangleResult {
  double distance = 0;      // ≥ 0; 0 when the backbone pierces or touches the triangle
  double lambda = 0;        // Bézier parameter of the closest backbone point
  Vec3 on_arc = Vec3::Zero();
  Vec3 on_triangle = Vec3::Zero();
};

SubArcTriangleResult distance_subarc_triangle(const SubArc& arc, const Vec3& v0, const Vec3& v1,
                                              const Vec3& v2);

}  // namespace cdecom
