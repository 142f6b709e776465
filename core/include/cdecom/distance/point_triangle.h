#pragma once
// Closest point of a triangle to a point (region-based, Ericson RTCD §5.1.5). Works for degenerate
// (zero-area) triangles too, where it returns the closest point of the longest edge.
#include "cdecom/types.h"

namespace cdecom {

Vec3 closest_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

inline double distance_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (p - closest_point_triangle(p, a, b, c)).norm();
}

}  // namespace cdecom
