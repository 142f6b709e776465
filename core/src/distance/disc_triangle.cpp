// Disc–triangle distance (design note §4.4). Completeness: a closest pair has a point on an edge
// of T or on the rim; edge points reduce to the crossing test or to a vertex (δ_D), rim points to
// the arc–triangle kernel.
#include "cdecom/distance/disc_triangle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cdecom/bvh/arc_circle.h"
#include "cdecom/distance/subarc_triangle.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom {
namespace {

// Any unit vector orthogonal to n (n unit).
Vec3 any_orthogonal(const Vec3& n) {
  const Vec3 axis = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  return (axis - axis.dot(n) * n).normalized();
}

// Does the segment [a, b] meet the disc? On success x is a common point.
bool segment_meets_disc(const Vec3& a, const Vec3& b, const Disc& d, Vec3& x) {
  const double ha = (a - d.centre).dot(d.normal), hb = (b - d.centre).dot(d.normal);
  if ((ha > 0 && hb > 0) || (ha < 0 && hb < 0)) return false;
  if (ha == 0 && hb == 0) {
    // The segment lies in the disc's plane: meets it iff the centre is within w of the segment.
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((d.centre - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    x = a + t * ab;
    return (x - d.centre).norm() <= d.radius;
  }
  x = a + (ha / (ha - hb)) * (b - a);
  const Vec3 r = x - d.centre;
  return (r - r.dot(d.normal) * d.normal).norm() <= d.radius;
}

}  // namespace

std::array<SubArc, 4> disc_rim(const Disc& disc) {
  const double w = disc.radius;
  const double kappa = 1.0 / w, len = 0.5 * std::acos(-1.0) * w;
  const Vec3 y = disc.normal;  // the torus axis of the rim is the disc normal
  const Vec3 u = any_orthogonal(y);
  // Start frame of the circle in the paper's convention: x outward (centre at origin − x/κ),
  // y the axis, z = x × y the tangent.
  Frame F = Frame::Identity();
  F.linear().col(0) = u;
  F.linear().col(1) = y;
  F.linear().col(2) = u.cross(y);
  F.translation() = disc.centre + w * u;
  // Four quarter-arcs by hand rather than by append_subarcs: κ·2πw rounds either side of 2π.
  std::array<SubArc, 4> rim;
  for (int k = 0; k < 4; ++k) {
    rim[k] = make_subarc(F, kappa, len, k);
    rim[k].section = -1;
    rim[k].count = 4;
  }
  return rim;
}

namespace {

// The crossing test and the vertex–disc distances δ_D: the candidates before the rim.
DiscTriangleResult before_rim(const Disc& disc, const Vec3* v) {
  DiscTriangleResult r;
  for (int k = 0; k < 3; ++k) {
    Vec3 x;
    if (segment_meets_disc(v[k], v[(k + 1) % 3], disc, x)) {
      r.distance = 0, r.on_disc = x, r.on_triangle = x;
      return r;
    }
  }
  r.distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double d = distance_point_disc(v[k], disc);
    if (d < r.distance) r.distance = d, r.on_triangle = v[k], r.on_disc = closest_point_disc(v[k], disc);
  }
  return r;
}

// The rim's quarter-arcs, each cut at the best so far (and the caller's cut): a cut kernel gives
// the uncut result whenever that would replace the best, so the minimum and its pair are unchanged.
void offer_rim(const std::array<SubArc, 4>& rim, const Vec3& v0, const Vec3& v1, const Vec3& v2, double upper,
               DiscTriangleResult& r) {
  for (const SubArc& arc : rim) {
    if (r.distance == 0) break;
    const SubArcTriangleResult k = distance_subarc_triangle(arc, v0, v1, v2, std::min(r.distance, upper), false);
    if (k.distance < r.distance) r.distance = k.distance, r.on_disc = k.on_arc, r.on_triangle = k.on_triangle;
  }
}

}  // namespace

DiscTriangleResult distance_disc_triangle(const Disc& disc, const std::array<SubArc, 4>& rim,
                                          const Vec3& v0, const Vec3& v1, const Vec3& v2, double upper) {
  const Vec3 v[3] = {v0, v1, v2};
  DiscTriangleResult r = before_rim(disc, v);
  offer_rim(rim, v0, v1, v2, upper, r);
  return r;
}

DiscTriangleResult distance_disc_triangle(const Disc& disc, const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                          double upper) {
  const Vec3 v[3] = {v0, v1, v2};
  DiscTriangleResult r = before_rim(disc, v);
  if (r.distance == 0) return r;
  // The rim lies on its circle: when that is no nearer than the candidates so far (or the cut),
  // no rim point can replace them (arc_circle.h; without axes its exact point–triangle test decides).
  if (circle_beyond_triangle(circle_about(disc.centre, disc.normal, disc.radius), v, TriangleAxes{},
                             std::min(r.distance, upper)))
    return r;
  offer_rim(disc_rim(disc), v0, v1, v2, upper, r);
  return r;
}

}  // namespace cdecom
