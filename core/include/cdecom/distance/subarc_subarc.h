#pragma once
// Exact distance between two sub-arc backbones (circular arcs of bend ≤ 90° as rational quadratic
// Béziers, straight segments as κ = 0), with a closest pair (motion-and-planning.md §4). Candidates:
// the four end points against the other sub-arc (point–sub-arc, exact-algorithm.md §2), and the
// interior critical points of A against B's circle, the real roots of one degree-12 Bernstein
// polynomial (isolated by bernstein_roots, §4.2). Centre-free: κ = 0 and tiny κ take one path.
#include "cdecom/kinematics/subarc.h"

namespace cdecom {

struct SubArcSubArcResult {
  double distance = 0;         // ≥ 0; 0 when the backbones cross or touch
  double sigma_a = 0;          // arc length of the closest point of A from A's start, in [0, ℓ_A]
  double sigma_b = 0;          // the same on B
  Vec3 on_a = Vec3::Zero();    // closest pair, |on_a − on_b| = distance up to rounding
  Vec3 on_b = Vec3::Zero();
  bool truncated = false;      // the root isolator overflowed (never seen; tests count it)
};

// Inputs: two sub-arcs as built by make_subarc (|θℓ| ≤ π/2, ℓ > 0). Allocation-free.
SubArcSubArcResult distance_subarc_subarc(const SubArc& a, const SubArc& b);

// The degree-12 Bernstein coefficients (and rounding magnitudes) whose real roots on [0, 1]
// contain every λ where A(λ) is a critical point of the distance to B's full circle (or line);
// exposed for tests.
void subarc_circle_critical_poly(const SubArc& a, const SubArc& b, double coeff[13], double magnitude[13]);

// Arc length along `arc` of its Bézier parameter λ (inverse of the stereographic map, §1).
double subarc_sigma_of_lambda(const SubArc& arc, double lambda);

}  // namespace cdecom
