// Closest point of a closed triangle to a point: Ericson, Real-Time Collision Detection §5.1.5,
// in triangle_closest.h (shared with the sub-arc–triangle kernel's end points).
#include "cdecom/distance/point_triangle.h"

#include "triangle_closest.h"

namespace cdecom {

Vec3 closest_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return detail::ClosestPointSetup(a, b, c).closest(p);
}

}  // namespace cdecom
