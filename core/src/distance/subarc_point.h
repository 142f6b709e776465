#pragma once
// Internal to the distance kernels (not installed): the sub-arc point B(λ) = N(λ)/D(λ) (§1
// "Sub-arcs"), inlined because the kernels evaluate it per root; the 1-norm their error bounds use;
// and a point's coordinates in a sub-arc's start frame with its radial offset from the arc's full
// circle, centre-free (design note §2).
#include <cmath>

#include "cdecom/kinematics/stable_functions.h"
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

// The point of the sub-arc nearest to p and its distance (§2), without trigonometry: the nearest
// point of the full circle is p's radial projection, in the start frame
// (−κc²/(h(g + h)), 0, c/h) with g = 1 + κa, h = √(g² + (κc)²) (the centre-free form of
// centre + (p − centre)/(κ|p − centre|)). It is the sub-arc's nearest point when it lies between the
// end planes (c > 0 and (p − B2)·t1 < 0: the planes through the axis and each end), otherwise an
// end is; an end is always a candidate (§2 step 3). `interior` says which won; σ there is
// sigma_on_circle(q), left to the callers that need it (the sub-arc–sub-arc kernel needs it for
// its closest pair only, not for every candidate).
struct NearestOnSubArc {
  double distance;
  Vec3 on_arc;
  bool interior;
  double end_sigma;  // 0 or ℓ when !interior
  ArcLocal q;        // p in the start frame
};
inline NearestOnSubArc nearest_on_subarc(const Vec3& p, const SubArc& arc) {
  NearestOnSubArc r;
  const double d0 = (p - arc.B0).norm(), d2 = (p - arc.B2).norm();
  r.interior = false;
  if (d0 <= d2)
    r.distance = d0, r.end_sigma = 0, r.on_arc = arc.B0;
  else
    r.distance = d2, r.end_sigma = arc.len, r.on_arc = arc.B2;
  r.q = arc_local(p, arc);
  const double a = r.q.a, b = r.q.b, c = r.q.c, k = arc.kappa;
  const double g = 1 + k * a;
  // g ≤ 0: p is on the axis or behind it, ≥ 90° from the start: only the ends can be nearest.
  if (!(g > 0 && c > 0 && (p - arc.B2).dot(arc.t1) < 0)) return r;
  const double drho = radial_offset(r.q, k);  // cancellation removed (§2 step 2)
  const double d_int = std::sqrt(drho * drho + b * b);
  if (d_int < r.distance) {
    const double kc = k * c, h = std::sqrt(g * g + kc * kc);
    r.distance = d_int;
    r.interior = true;
    r.on_arc = arc.B0 + (-kc * c / (h * (g + h))) * arc.f0.linear().col(0) + (c / h) * arc.f0.linear().col(2);
  }
  return r;
}

// σ* = atan2(κc, g)/κ of a point q (start frame) without the division by κ (§2 step 1), in [0, ℓ].
inline double sigma_on_circle(const ArcLocal& q, const SubArc& arc) {
  const double g = 1 + arc.kappa * q.a;
  return std::fmin(std::fmax((q.c / g) * atanc(arc.kappa * q.c / g), 0.0), arc.len);
}

}  // namespace cdecom::detail
