#pragma once
// Distance from a point to a closed disc (centre C, unit normal t, radius w): the end caps of the
// flat model, δ_D of design note §2 "Distances to the solids".
#include <algorithm>
#include <cmath>

#include "cdecom/types.h"

namespace cdecom {

struct Disc {
  Vec3 centre = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
  double radius = 0;
};

// Closest point of the disc to p. A point on the normal line through the centre maps to the centre.
inline Vec3 closest_point_disc(const Vec3& p, const Disc& d) {
  const Vec3 r = p - d.centre;
  const Vec3 q = r - r.dot(d.normal) * d.normal;  // in-plane offset
  const double qn = q.norm();
  return qn <= d.radius ? Vec3(d.centre + q) : Vec3(d.centre + (d.radius / qn) * q);
}

// δ_D(p) = sqrt(α² + max(0, |q| − w)²), written without forming the closest point.
inline double distance_point_disc(const Vec3& p, const Disc& d) {
  const Vec3 r = p - d.centre;
  const double alpha = r.dot(d.normal);
  const double excess = std::max(0.0, (r - alpha * d.normal).norm() - d.radius);
  return std::sqrt(alpha * alpha + excess * excess);
}

}  // namespace cdecom
