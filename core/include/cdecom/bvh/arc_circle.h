#pragma once
// The circle that carries a section's backbone, as a culling bound against triangles and boxes
// (beside design note §4.5's spheres; §1: the binormal y is the torus axis). The backbone lies on
// that circle, so a triangle's distance to the whole circle bounds its distance to the section
// from below. Unlike the sub-arc spheres it stays tight all along an arm lying over a surface:
// there a triangle is farther from the circle either across its plane or radially, by about the
// clearance itself.
//
// Only a bound: the exact kernel stays centre-free (§1 "The circle centre is never formed"). The
// centre lies 1/|κ| away and carries an error of order u/|κ|; `slack` covers that many times over.
#include <algorithm>
#include <cmath>

#include "cdecom/distance/point_triangle.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/mesh/triangle_axes.h"
#include "cdecom/types.h"

namespace cdecom {

struct ArcCircle {
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();  // unit normal of the circle's plane
  double radius = 0;          // 1/|κ|
  double slack = 0;           // subtracted from every bound: the circle's and the bound's rounding
  bool valid = false;         // false for a straight or nearly straight section: no bound then
};

// The circle of the section whose first sub-arc is `first`: centre B0 − x/κ (the arc turns towards
// −x for κ > 0, §1), axis the start frame's y. Every sub-arc of the section is F·A(κ, jℓ) of that
// frame F, so all lie on this one circle, to rounding far below `slack`. Not valid when
// |κ|·(|B0|∞ + s) < 10⁻⁶ (s the section's length): the centre would lie a million arm lengths away
// and bound nothing.
ArcCircle section_circle(const SubArc& first);

// The circle of radius r > 0 about `centre` in the plane normal to the unit `axis` (a disc's rim),
// with the slack for its own rounding and that of sub-arcs built on it (10⁻¹² of r + |centre|∞).
ArcCircle circle_about(const Vec3& centre, const Vec3& axis, double r);

// Is the circle (hence the sub-arc) certainly at least `bound` (≥ 0) from the closed triangle
// v[0..2] with axes ax (triangle_axes)? False when that is not certain. From the signed heights h
// above the circle's plane and the distances ρ from its axis: a point at height h and axis distance
// ρ is sqrt(h² + (ρ − R)²) from the circle, so a triangle within the cylinder ρ < R is at least
// sqrt(h_min² + (R − ρ_max)²) away (ρ is convex, so ρ_max is at a vertex; h_min is 0 when the
// triangle crosses the plane), and any triangle at least h_min and dist(centre, T) − R away. That
// last distance is taken from the triangle's axes first (height and edge-line excess, a lower
// bound), exactly only when its nearest vertex leaves the test a chance.
inline bool circle_beyond_triangle(const ArcCircle& c, const Vec3* v, const TriangleAxes& ax, double bound) {
  if (!c.valid) return false;
  double h[3], rho2[3];
  for (int k = 0; k < 3; ++k) {
    const Vec3 d = v[k] - c.centre;
    h[k] = c.axis.dot(d);
    rho2[k] = c.axis.cross(d).squaredNorm();  // no cancellation near the axis, unlike |d|² − h²
  }
  const bool above = h[0] > 0 && h[1] > 0 && h[2] > 0, below = h[0] < 0 && h[1] < 0 && h[2] < 0;
  const double h_min = above || below ? std::min({std::abs(h[0]), std::abs(h[1]), std::abs(h[2])}) : 0.0;
  const double rho2_max = std::max({rho2[0], rho2[1], rho2[2]});
  const double q[3] = {rho2[0] + h[0] * h[0], rho2[1] + h[1] * h[1], rho2[2] + h[2] * h[2]};
  // Rounding of h, ρ and the distances below: a few ulps of |v − centre| ≤ the largest of them.
  const double need = bound + c.slack + 1e-14 * std::sqrt(std::max({q[0], q[1], q[2]}));
  if (rho2_max < c.radius * c.radius) {
    const double gap = c.radius - std::sqrt(rho2_max);
    return h_min * h_min + gap * gap >= need * need;
  }
  if (h_min >= need) return true;
  const double reach = c.radius + need;  // dist(centre, T) must reach this
  if (std::min({q[0], q[1], q[2]}) < reach * reach) return false;  // a vertex is nearer: no chance
  const double plane = ax.normal.dot(c.centre - v[0]);
  double excess = 0;
  for (int k = 0; k < 3; ++k) excess = std::max(excess, ax.edge_out[k].dot(c.centre - v[k]));
  if (plane * plane + excess * excess >= reach * reach) return true;
  return distance_point_triangle(c.centre, v[0], v[1], v[2]) >= reach;
}

// A lower bound on the distance from the circle (hence from the sub-arc) to the box [lo, hi];
// ≤ 0 when nothing is known. The same two facts as above with the box's extremes: its heights
// form an interval (h_min 0 when it holds 0), and its points are between d_min and d_max from the
// centre, where ρ ≤ d ≤ d_max; so a box inside the sphere (d_max < R) is at least
// sqrt(h_min² + (R − d_max)²) away, and any box at least max(h_min, d_min − R).
inline double circle_box_lower_bound(const ArcCircle& c, const Vec3& lo, const Vec3& hi) {
  if (!c.valid) return 0;
  const Vec3 mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const double hc = c.axis.dot(mid - c.centre), hr = c.axis.cwiseAbs().dot(half);
  const double h_min = std::max(std::abs(hc) - hr, 0.0);
  double far2 = 0, near2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double a = lo[k] - c.centre[k], b = hi[k] - c.centre[k];
    far2 += std::max(a * a, b * b);
    const double e = a > 0 ? a : (b < 0 ? b : 0.0);
    near2 += e * e;
  }
  const double d_max = std::sqrt(far2);
  const double slack = c.slack + 1e-14 * d_max;
  if (d_max < c.radius) {
    const double gap = c.radius - d_max;
    return std::sqrt(h_min * h_min + gap * gap) - slack;
  }
  return std::max(h_min, std::sqrt(near2) - c.radius) - slack;
}

}  // namespace cdecom
