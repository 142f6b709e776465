#pragma once
// Sutherland–Hodgman clip of a triangle to a sub-arc's wedge W_j (design note §2, §4.4): the
// intersection of {(p−B0)·t0 ≥ 0} and {(p−B2)·t1 ≤ 0}, a convex polygon of at most 5 vertices.
#include <array>

#include "cdecom/kinematics/subarc.h"

namespace cdecom {

struct ClippedPolygon {
  std::array<Vec3, 5> v;  // convex, in the triangle's winding order
  int n = 0;              // 0 (empty), 1 (point), 2 (segment) or 3..5
};

// Where the triangle lies relative to W_j, from the signs of its vertices' plane distances.
enum class WedgeSide { inside, outside, straddles };

// A vertex whose signed distance to a wedge plane is ≥ −eps counts as inside (§4.4 "keep points
// with |signed distance| ≤ ε"), so a face lying in a cap plane is kept despite rounding.
WedgeSide classify_triangle_wedge(const SubArc& arc, const Vec3& a, const Vec3& b, const Vec3& c,
                                  double eps);

// T ∩ W_j. Consecutive vertices that coincide exactly are merged, so n < 3 reports a degenerate
// result. eps ≥ 0 as above.
ClippedPolygon clip_triangle_wedge(const SubArc& arc, const Vec3& a, const Vec3& b, const Vec3& c,
                                   double eps);

}  // namespace cdecom
