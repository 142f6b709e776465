// Sutherland–Hodgman clip of a triangle to a sub-arc's wedge W_j (design note §2, §4.4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cdecom/clip/wedge_triangle.h"
#include "cdecom/distance/point_solid.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

namespace {

SubArc first_subarc(const Arm& arm) { return make_subarcs(arm, forward_kinematics(arm)).front(); }

double polygon_area(const ClippedPolygon& p) {
  Vec3 s = Vec3::Zero();
  for (int k = 1; k + 1 < p.n; ++k) s += (p.v[k] - p.v[0]).cross(p.v[k + 1] - p.v[0]);
  return 0.5 * s.norm();
}

// Is x (in the plane of the convex polygon, normal n) inside it, with margin tol?
bool in_convex_polygon(const ClippedPolygon& p, const Vec3& n, const Vec3& x, double tol) {
  if (p.n < 3) return false;
  for (int k = 0; k < p.n; ++k) {
    const Vec3 e = p.v[(k + 1) % p.n] - p.v[k];
    if (n.dot(e.cross(x - p.v[k])) < -tol * e.norm()) return false;
  }
  return true;
}

}  // namespace

TEST(WedgeClip, StraightSlabAnalyticCases) {
  const SubArc arc = first_subarc(arm_of({{0, 1, 0, 0.1}}));  // slab 0 ≤ z ≤ 1
  // Inside: unchanged.
  auto in = clip_triangle_wedge(arc, Vec3(0, 0, 0.2), Vec3(1, 0, 0.3), Vec3(0, 1, 0.8), 0);
  ASSERT_EQ(in.n, 3);
  EXPECT_EQ(in.v[0], Vec3(0, 0, 0.2));
  EXPECT_EQ(classify_triangle_wedge(arc, Vec3(0, 0, 0.2), Vec3(1, 0, 0.3), Vec3(0, 1, 0.8), 0), WedgeSide::inside);
  // Outside (beyond the tip plane).
  EXPECT_EQ(clip_triangle_wedge(arc, Vec3(0, 0, 1.2), Vec3(1, 0, 1.3), Vec3(0, 1, 1.8), 0).n, 0);
  EXPECT_EQ(classify_triangle_wedge(arc, Vec3(0, 0, 1.2), Vec3(1, 0, 1.3), Vec3(0, 1, 1.8), 0), WedgeSide::outside);
  // A vertical triangle through both planes: a vertex below, one above, one inside -> 5 vertices.
  const Vec3 a(0, 0, -1), b(2, 0, 2), c(-1, 0, 0.5);
  EXPECT_EQ(classify_triangle_wedge(arc, a, b, c, 0), WedgeSide::straddles);
  const ClippedPolygon p = clip_triangle_wedge(arc, a, b, c, 0);
  EXPECT_EQ(p.n, 5);
  for (int k = 0; k < p.n; ++k) {
    EXPECT_GE(p.v[k].z(), -1e-15);
    EXPECT_LE(p.v[k].z(), 1 + 1e-15);
    EXPECT_NEAR(p.v[k].y(), 0, 0);
  }
  // Area of the strip 0 ≤ z ≤ 1 of the triangle, by the x-extent at each height (linear pieces).
  auto width = [&](double z) {  // horizontal extent of the triangle at height z
    double lo = 1e300, hi = -1e300;
    const Vec3 v[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Vec3 &p0 = v[k], &p1 = v[(k + 1) % 3];
      if ((p0.z() - z) * (p1.z() - z) <= 0 && p0.z() != p1.z()) {
        const double x = p0.x() + (z - p0.z()) / (p1.z() - p0.z()) * (p1.x() - p0.x());
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
    }
    return hi - lo;
  };
  // Piecewise linear in z with a kink at z = 0.5 (vertex c): Simpson on each piece is exact.
  const double area = (0.5 / 6) * (width(0) + 4 * width(0.25) + width(0.5)) +
                      (0.5 / 6) * (width(0.5) + 4 * width(0.75) + width(1));
  EXPECT_NEAR(polygon_area(p), area, 1e-14);
}

TEST(WedgeClip, EpsilonKeepsAFaceLyingInTheCapPlane) {
  // §4.4: keep points with |signed distance| ≤ ε, so a face in H_0 perturbed by rounding survives.
  const SubArc arc = first_subarc(default_arm());  // H_0 is z = 0, t0 = +z
  const Vec3 a(-0.1, -0.1, -1e-16), b(0.1, -0.1, -2e-16), c(0, 0.1, -1e-16);
  EXPECT_EQ(clip_triangle_wedge(arc, a, b, c, 0).n, 0);
  EXPECT_EQ(classify_triangle_wedge(arc, a, b, c, 0), WedgeSide::outside);
  const ClippedPolygon kept = clip_triangle_wedge(arc, a, b, c, 1e-12);
  EXPECT_EQ(kept.n, 3);
  EXPECT_EQ(classify_triangle_wedge(arc, a, b, c, 1e-12), WedgeSide::inside);
  // A triangle touching H_0 in one vertex gives a single point.
  const ClippedPolygon pt = clip_triangle_wedge(arc, Vec3(0, 0, 0), Vec3(0.1, 0, -0.5), Vec3(0, 0.1, -0.5), 0);
  ASSERT_EQ(pt.n, 1);
  EXPECT_EQ(pt.v[0], Vec3(0, 0, 0));
}

TEST(WedgeClip, RandomTrianglesMatchPointMembership) {
  // Random curved sub-arcs and triangles: the clipped polygon is convex, has ≤ 5 vertices, lies in
  // W_j, and contains exactly the triangle's sample points that lie in W_j (away from the planes).
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  int straddling = 0, five = 0;
  for (int c = 0; c < cases(10000); ++c) {
    const Arm arm = random_arm(rng, 1);
    const auto arcs = make_subarcs(arm, forward_kinematics(arm));
    const SubArc& arc = arcs[static_cast<std::size_t>(u(rng) * arcs.size()) % arcs.size()];
    const Vec3 centre = arc.point(u(rng)) + 0.3 * u(rng) * random_unit(rng);
    const double size = 0.05 + 0.6 * u(rng);
    const Vec3 v0 = centre + size * random_unit(rng), v1 = centre + size * random_unit(rng),
               v2 = centre + size * random_unit(rng);
    const Vec3 n = (v1 - v0).cross(v2 - v0);
    if (n.norm() < 1e-3 * size * size) continue;
    const ClippedPolygon p = clip_triangle_wedge(arc, v0, v1, v2, 0);
    ASSERT_LE(p.n, 5);
    const WedgeSide side = classify_triangle_wedge(arc, v0, v1, v2, 0);
    if (side == WedgeSide::inside) {
      EXPECT_EQ(p.n, 3);
    }
    if (side == WedgeSide::outside) {
      EXPECT_EQ(p.n, 0);
    }
    straddling += side == WedgeSide::straddles;
    five += p.n == 5;
    const double scale = 1e-13 * (1 + centre.norm() + size);
    for (int k = 0; k < p.n; ++k) {
      EXPECT_TRUE(in_wedge(p.v[k], arc, scale));
      EXPECT_LT(std::abs(n.normalized().dot(p.v[k] - v0)), scale);  // stays in the plane
      if (p.n >= 3) {                                                // convex, same winding as T
        const Vec3 e0 = p.v[(k + 1) % p.n] - p.v[k], e1 = p.v[(k + 2) % p.n] - p.v[(k + 1) % p.n];
        EXPECT_GE(n.dot(e0.cross(e1)), -scale * n.norm() * size);
      }
    }
    for (int s = 0; s < 8; ++s) {
      double b1 = u(rng), b2 = u(rng);
      if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
      const Vec3 x = v0 + b1 * (v1 - v0) + b2 * (v2 - v0);
      const double d0 = (x - arc.B0).dot(arc.t0), d1 = (arc.B2 - x).dot(arc.t1);
      if (std::abs(d0) < 1e-9 || std::abs(d1) < 1e-9) continue;
      EXPECT_EQ(in_wedge(x, arc), in_convex_polygon(p, n.normalized(), x, 1e-12)) << "case " << c;
    }
  }
  EXPECT_GT(straddling, cases(10000) / 10);
  EXPECT_GT(five, 0);
}
