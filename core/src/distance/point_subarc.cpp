// Distance from a point to a sub-arc backbone: the centre-free formula of design note §2
// ("Stable point–sub-arc distance"). No 1/κ, so κ = 0 and tiny κ take the same path.
#include "cdecom/distance/point_subarc.h"

#include <cmath>

#include "cdecom/kinematics/forward.h"
#include "cdecom/kinematics/stable_functions.h"
#include "subarc_point.h"

namespace cdecom {

PointSubArcResult distance_point_subarc(const Vec3& p, const SubArc& arc) {
  PointSubArcResult r;
  // The endpoints are always candidates (§2 step 3).
  const double d0 = (p - arc.B0).norm(), d2 = (p - arc.B2).norm();
  if (d0 <= d2) {
    r.distance = d0, r.sigma = 0, r.on_arc = arc.B0;
  } else {
    r.distance = d2, r.sigma = arc.len, r.on_arc = arc.B2;
  }

  // Local coordinates in the start frame (origin B0, x outward normal, y binormal, z tangent).
  const detail::ArcLocal q = detail::arc_local(p, arc);
  const double a = q.a, b = q.b, c = q.c;
  const double k = arc.kappa;
  const double g = 1 + k * a;
  // g ≤ 0: p is on the axis or behind it; its angle is ≥ 90° from the start, so only the
  // endpoints can be nearest (§2 step 3).
  if (!(g > 0)) return r;

  // σ* = atan2(κc, g)/κ without the division by κ (§2 step 1).
  const double sigma = (c / g) * atanc(k * c / g);
  if (!(sigma > 0 && sigma < arc.len)) return r;

  // Radial offset from the circle with the cancellation removed (§2 step 2).
  const double drho = detail::radial_offset(q, k);
  const double d_int = std::sqrt(drho * drho + b * b);
  if (d_int < r.distance) {
    r.distance = d_int;
    r.sigma = sigma;
    r.on_arc = backbone_point(arc.f0, k, sigma);
  }
  return r;
}

}  // namespace cdecom
