#pragma once
// Internal: a triangle normal that stays accurate for slivers (shared by the point–triangle and
// sub-arc–triangle queries; not installed).
#include <algorithm>

#include "cdecom/types.h"

namespace cdecom::detail {

// Unnormalised normal with the orientation of (b−a) × (c−a) and length twice the area, computed
// as (longest edge) × (height vector of the opposite vertex). For a sliver, (b−a) × (c−a) errs in
// every direction by u·diam², tilting the plane about its short axis; this form errs only by a
// rotation about the long edge, which moves heights of points over the triangle by O(u·diam).
inline Vec3 stable_triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double lab = ab.squaredNorm(), lbc = bc.squaredNorm(), lca = ca.squaredNorm();
  Vec3 e, f;  // a cyclic pair (V_{i+1} − V_i, V_{i+2} − V_i) with e the longest edge
  if (lab >= lbc && lab >= lca) e = ab, f = c - a;
  else if (lbc >= lca) e = bc, f = a - b;
  else e = ca, f = b - c;
  const double ee = e.squaredNorm();
  if (!(ee > 0)) return Vec3::Zero();
  return e.cross(f - (f.dot(e) / ee) * e);
}

}  // namespace cdecom::detail
