// Segment–segment (Ericson RTCD §5.1.9) and segment–triangle distance. The closest pair of a
// segment and a triangle has a segment endpoint, a triangle edge, or a crossing point.
#include "cdecom/distance/segment_triangle.h"

#include <algorithm>
#include <cmath>

#include "cdecom/distance/point_triangle.h"

namespace cdecom {

double distance_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (!(a > 0) && !(e > 0)) return r.norm();
  if (!(a > 0)) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (!(e > 0)) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - q0 - t * d2).norm();
}

double distance_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Crossing: the endpoints on opposite sides of the plane and the crossing point inside.
  const Vec3 n = (b - a).cross(c - a);
  const double h0 = n.dot(p0 - a), h1 = n.dot(p1 - a);
  if ((h0 <= 0 && h1 >= 0) || (h0 >= 0 && h1 <= 0)) {
    if (h0 != h1) {
      const Vec3 x = p0 + (h0 / (h0 - h1)) * (p1 - p0);
      const double s0 = n.dot((b - a).cross(x - a)), s1 = n.dot((c - b).cross(x - b)), s2 = n.dot((a - c).cross(x - c));
      if (s0 >= 0 && s1 >= 0 && s2 >= 0) return 0;
    }
  }
  double d = std::min(distance_point_triangle(p0, a, b, c), distance_point_triangle(p1, a, b, c));
  d = std::min(d, distance_segment_segment(p0, p1, a, b));
  d = std::min(d, distance_segment_segment(p0, p1, b, c));
  return std::min(d, distance_segment_segment(p0, p1, c, a));
}

double distance_point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp(d.dot(p - a) / dd, 0.0, 1.0) : 0.0;
  return (p - a - t * d).norm();
}

double distance_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3* v, const TriangleAxes& axes, double h0,
                                 double h1) {
  if (!((h0 > 0 && h1 > 0) || (h0 < 0 && h1 < 0)) || axes.normal.isZero(0))
    return distance_segment_triangle(p0, p1, v[0], v[1], v[2]);
  double s0[3], s1[3];  // signed distances outside each edge line (≤ 0: inner side)
  for (int k = 0; k < 3; ++k) {
    s0[k] = axes.edge_out[k].dot(p0 - v[k]);
    s1[k] = axes.edge_out[k].dot(p1 - v[k]);
  }
  auto end_distance = [&](const Vec3& p, const double* s, double h) {
    double d = INFINITY;
    for (int k = 0; k < 3; ++k)
      if (s[k] > 0) d = std::min(d, distance_point_segment(p, v[k], v[(k + 1) % 3]));
    return d == INFINITY ? std::abs(h) : d;
  };
  double d = std::min(end_distance(p0, s0, h0), end_distance(p1, s1, h1));
  for (int k = 0; k < 3; ++k)
    if (!(s0[k] < 0 && s1[k] < 0)) d = std::min(d, distance_segment_segment(p0, p1, v[k], v[(k + 1) % 3]));
  return d;
}

}  // namespace cdecom
