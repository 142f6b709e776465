#pragma once
// Internal to the distance kernels (not installed): the sub-arc point B(λ) = N(λ)/D(λ) (§1
// "Sub-arcs"), inlined because the kernels evaluate it per root; the 1-norm their error bounds use;
// and a point's coordinates in a sub-arc's start frame with its radial offset from the arc's full
// circle, centre-free (design note §2).
#include <cmath>

#include "cdecom/kinematics/subarc.h"

namespace cdecom::detail {

inline Vec3 bezier_point(const SubArc& arc, double t) {
  const double s = 1 - t;
  const double b0 = s * s, b1 = 2 * arc.omega * t * s, b2 = t * t;
  return (b0 * arc.B0 + b1 * arc.B1 + b2 * arc.B2) / (b0 + b1 + b2);
}

inline double norm1(const Vec3& a) { return std::abs(a.x()) + std::abs(a.y()) + std::abs(a.z()); }

// p in the start frame of `arc`: a along x (outward normal), b along y (binormal), c along z (tangent).
struct ArcLocal {
  double a, b, c;
};
inline ArcLocal arc_local(const Vec3& p, const SubArc& arc) {
  const Vec3 q = p - arc.f0.translation();
  return {q.dot(arc.f0.linear().col(0)), q.dot(arc.f0.linear().col(1)), q.dot(arc.f0.linear().col(2))};
}

// Signed radial offset of p from the full circle of curvature κ (its tangent line when κ = 0), with
// the cancellation removed (§2 step 2): (2a + κ(a² + c²)) / (1 + √((1 + κa)² + (κc)²)).
inline double radial_offset(const ArcLocal& q, double kappa) {
  const double g = 1 + kappa * q.a, kc = kappa * q.c;
  return (2 * q.a + kappa * (q.a * q.a + q.c * q.c)) / (1 + std::sqrt(g * g + kc * kc));
}

}  // namespace cdecom::detail
