#pragma once
// Internal: the closest point of a closed triangle to a point (Ericson, Real-Time Collision
// Detection §5.1.5: Voronoi regions of the vertices, edges and face, with a guard for zero-area
// triangles), split into the triangle's setup and the per-point tests, so that a kernel querying
// several points against one triangle sets it up once. Not installed.
#include <algorithm>
#include <cmath>

#include "cdecom/types.h"
#include "triangle_normal.h"

namespace cdecom::detail {

// Closest point of the segment [a, b]; a point segment returns a.
inline Vec3 closest_point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0)) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

struct ClosestPointSetup {
  const Vec3 &a, &b, &c;
  Vec3 ab, ac, bc, n;  // n: stable_triangle_normal(a, b, c), length twice the area
  double diam2, nn;
  // Zero-area (or nearly so, area < 64u·diam² as in design note §4.3): the face region and the
  // barycentric divisions are meaningless, so the triangle is the union of its three edges.
  bool degenerate;

  ClosestPointSetup(const Vec3& a_, const Vec3& b_, const Vec3& c_)
      : a(a_), b(b_), c(c_), ab(b_ - a_), ac(c_ - a_), bc(c_ - b_), n(stable_triangle_normal(a_, b_, c_)) {
    diam2 = std::max({ab.squaredNorm(), ac.squaredNorm(), bc.squaredNorm()});
    nn = n.squaredNorm();
    degenerate = !(std::sqrt(nn) > 128.0 * 0x1p-53 * diam2);
  }

  Vec3 closest(const Vec3& p) const {
    if (degenerate) {
      const Vec3 q[3] = {closest_point_segment(p, a, b), closest_point_segment(p, a, c),
                         closest_point_segment(p, b, c)};
      int best = 0;
      double best_d2 = (p - q[0]).squaredNorm();
      for (int k = 1; k < 3; ++k) {
        const double d2 = (p - q[k]).squaredNorm();
        if (d2 < best_d2) best_d2 = d2, best = k;
      }
      return q[best];
    }
    // Ericson's region tests. The scaled barycentrics va, vb, vc are formed as n·(edge × (p−v))
    // rather than by his Lagrange-identity products, which cancel catastrophically for slivers.
    // Vertex region A.
    const Vec3 ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    // Vertex region B.
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    // Edge region AB.
    const double vc = n.dot(ab.cross(ap));
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    // Vertex region C.
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    // Edge region AC.
    const double vb = n.dot((a - c).cross(cp));
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    // Edge region BC.
    const double va = n.dot(bc.cross(bp));
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * bc;
    // Face region: the foot of the perpendicular (more accurate than recombining barycentrics).
    return p - (n.dot(ap) / nn) * n;
  }
};

}  // namespace cdecom::detail
