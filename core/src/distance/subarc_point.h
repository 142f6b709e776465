#pragma once
// Internal to the distance kernels (not installed): the sub-arc point B(λ) = N(λ)/D(λ) (§1
// "Sub-arcs"), inlined because the kernels evaluate it per root, and the 1-norm their error
// bounds use.
#include <cmath>

#include "cdecom/kinematics/subarc.h"

namespace cdecom::detail {

inline Vec3 bezier_point(const SubArc& arc, double t) {
  const double s = 1 - t;
  const double b0 = s * s, b1 = 2 * arc.omega * t * s, b2 = t * t;
  return (b0 * arc.B0 + b1 * arc.B1 + b2 * arc.B2) / (b0 + b1 + b2);
}

inline double norm1(const Vec3& a) { return std::abs(a.x()) + std::abs(a.y()) + std::abs(a.z()); }

}  // namespace cdecom::detail
