// Sutherland–Hodgman against the two half-spaces of W_j (design note §4.4). Each half-space adds
// at most one vertex, hence at most 5.
#include "cdecom/clip/wedge_triangle.h"

#include <algorithm>

namespace cdecom {
namespace {

// Signed distances (positive inside) of a point to the two wedge planes.
inline double plane0(const SubArc& arc, const Vec3& p) { return (p - arc.B0).dot(arc.t0); }
inline double plane1(const SubArc& arc, const Vec3& p) { return (arc.B2 - p).dot(arc.t1); }

// Clips in[0..n) by {d(p) ≥ −eps} into out; returns the new count.
template <class Dist>
int clip_half_space(const Vec3* in, int n, Vec3* out, double eps, Dist dist) {
  if (n == 0) return 0;
  double d[5];
  for (int k = 0; k < n; ++k) d[k] = dist(in[k]);
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int l = (k + 1) % n;
    const bool kin = d[k] >= -eps, lin = d[l] >= -eps;
    if (kin) out[m++] = in[k];
    if (kin != lin) {
      // The crossing of the plane d = 0; the clamp matters only for a kept vertex in (−eps, 0).
      const double t = std::clamp(d[k] / (d[k] - d[l]), 0.0, 1.0);
      out[m++] = in[k] + t * (in[l] - in[k]);
    }
    if (n == 1) break;
  }
  return m;
}

}  // namespace

WedgeSide classify_triangle_wedge(const SubArc& arc, const Vec3& a, const Vec3& b, const Vec3& c,
                                  double eps) {
  const double p0[3] = {plane0(arc, a), plane0(arc, b), plane0(arc, c)};
  const double p1[3] = {plane1(arc, a), plane1(arc, b), plane1(arc, c)};
  if ((p0[0] < -eps && p0[1] < -eps && p0[2] < -eps) || (p1[0] < -eps && p1[1] < -eps && p1[2] < -eps))
    return WedgeSide::outside;
  if (p0[0] >= -eps && p0[1] >= -eps && p0[2] >= -eps && p1[0] >= -eps && p1[1] >= -eps && p1[2] >= -eps)
    return WedgeSide::inside;
  return WedgeSide::straddles;
}

ClippedPolygon clip_triangle_wedge(const SubArc& arc, const Vec3& a, const Vec3& b, const Vec3& c,
                                   double eps) {
  Vec3 tri[3] = {a, b, c};
  Vec3 mid[5];
  ClippedPolygon out;
  const int n1 = clip_half_space(tri, 3, mid, eps, [&](const Vec3& p) { return plane0(arc, p); });
  const int n2 = clip_half_space(mid, n1, out.v.data(), eps, [&](const Vec3& p) { return plane1(arc, p); });
  // Merge exact duplicates (clamped crossings coincide with their vertex).
  int m = 0;
  for (int k = 0; k < n2; ++k)
    if (m == 0 || out.v[k] != out.v[m - 1]) out.v[m++] = out.v[k];
  while (m > 1 && out.v[m - 1] == out.v[0]) --m;
  out.n = m;
  return out;
}

}  // namespace cdecom
