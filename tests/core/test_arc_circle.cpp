// The circle of a section's backbone as a culling bound (bvh/arc_circle.h): analytic triangles and
// boxes against a unit circle, every sub-arc on its section's circle, and, as property tests, the
// bounds never above the exact kernel's distance (triangles) or a point's exact distance (boxes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "cdecom/bvh/arc_circle.h"
#include "cdecom/distance/point_subarc.h"
#include "cdecom/distance/subarc_triangle.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/mesh/triangle_axes.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

namespace {

// The sub-arcs of each section of `arm`, section by section.
std::vector<std::vector<SubArc>> sections_of(const Arm& arm) {
  std::vector<std::vector<SubArc>> out(arm.sections.size());
  for (const SubArc& a : make_subarcs(arm, forward_kinematics(arm))) out[static_cast<std::size_t>(a.section)].push_back(a);
  return out;
}

// Distance from p to the full circle: sqrt(h² + (ρ − R)²).
double circle_distance(const ArcCircle& c, const Vec3& p) {
  const Vec3 d = p - c.centre;
  const double h = c.axis.dot(d), rho = c.axis.cross(d).norm();
  return std::hypot(h, rho - c.radius);
}

// One section of curvature 1 from the origin along z: the circle of radius 1 about (−1, 0, 0), axis y.
ArcCircle unit_circle() {
  Arm arm;
  arm.sections = {{1.0, 2.0, 0.0, 0.1}};
  return section_circle(make_subarcs(arm, forward_kinematics(arm)).at(0));
}

bool beyond(const ArcCircle& c, const Vec3& a, const Vec3& b, const Vec3& d, double bound) {
  const Vec3 v[3] = {a, b, d};
  return circle_beyond_triangle(c, v, triangle_axes(a, b, d), bound);
}

}  // namespace

TEST(ArcCircle, UnitCircleAnalytic) {
  const ArcCircle c = unit_circle();
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR((c.centre - Vec3(-1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(std::abs(c.axis.y()), 1, 1e-15);
  EXPECT_DOUBLE_EQ(c.radius, 1);
  const Vec3 C = c.centre, Y = c.axis;
  const double tiny = 1e-9;
  // Above the plane (h = 0.5) within the cylinder, the farthest vertex 0.3 off the axis: the
  // nearest circle point to the triangle is sqrt(0.5² + 0.7²) away, and the bound is exactly that.
  const Vec3 x(1, 0, 0), z(0, 0, 1);
  const Vec3 a = C + 0.5 * Y + 0.3 * x, b = C + 0.5 * Y + 0.1 * z, d = C + 0.5 * Y - 0.2 * x - 0.1 * z;
  EXPECT_TRUE(beyond(c, a, b, d, std::sqrt(0.74) - tiny));
  EXPECT_FALSE(beyond(c, a, b, d, std::sqrt(0.74) + tiny));
  // The same triangle across the plane: only the radial gap is left, 0.7.
  const Vec3 a2 = a - 1.0 * Y;
  EXPECT_TRUE(beyond(c, a2, b, d, 0.7 - tiny));
  EXPECT_FALSE(beyond(c, a2, b, d, 0.7 + tiny));
  // Outside the sphere, in the plane, facing the circle with an edge (the triangle's axes decide):
  // 2 from the centre, 1 from the circle.
  const Vec3 e = C + 2 * x - 0.1 * z, f = C + 2 * x + 0.1 * z, g = C + 2.5 * x;
  EXPECT_TRUE(beyond(c, e, f, g, 1 - tiny));
  EXPECT_FALSE(beyond(c, e, f, g, 1 + tiny));
  // Facing it with a corner (the axes bound falls short: the point–triangle distance decides).
  const Vec3 p = C + 1.5 * x + 1.5 * z, q = C + 2.5 * x + 1.5 * z, r = C + 1.5 * x + 2.5 * z;
  const double corner = 1.5 * std::sqrt(2.0) - 1;
  EXPECT_TRUE(beyond(c, p, q, r, corner - tiny));
  EXPECT_FALSE(beyond(c, p, q, r, corner + tiny));
  // A triangle through the circle: nothing is certain.
  EXPECT_FALSE(beyond(c, C + x - 0.1 * Y, C + x + 0.1 * Y + 0.1 * z, C + x + 0.1 * Y - 0.1 * z, 0.0));

  // Boxes. One about the axis above the plane: h_min = 0.3, d_max = sqrt(0.33).
  const Vec3 half(0.2, 0.1, 0.2);
  const double inside = circle_box_lower_bound(c, C + Vec3(0, 0.4 * Y.y(), 0) - half, C + Vec3(0, 0.4 * Y.y(), 0) + half);
  EXPECT_NEAR(inside, std::hypot(0.3, 1 - std::sqrt(0.33)), 1e-11);
  // One outside the sphere, its face 2 from the centre: 1 from the circle (exact here).
  EXPECT_NEAR(circle_box_lower_bound(c, C + Vec3(2, -0.1, -0.1), C + Vec3(2.2, 0.1, 0.1)), 1, 1e-11);
  // One holding a circle point: nothing.
  EXPECT_LE(circle_box_lower_bound(c, C + Vec3(0.9, -0.1, -0.1), C + Vec3(1.1, 0.1, 0.1)), 0);
}

TEST(ArcCircle, EverySubArcOfASectionLiesOnItsCircle) {
  // Sections of 1-5 sub-arcs (bends to ~2π), straight and tiny curvatures, near and 50 m away:
  // each sub-arc's backbone is within 0.1 % of the slack of the first sub-arc's circle; no circle
  // is claimed for κ = 0 or tiny κ.
  std::mt19937_64 rng(2012);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (int c = 0; c < cases(2000); ++c) {
    Arm arm = random_arm(rng);
    if (c % 5 == 0) arm.base.translation() += 50 * random_unit(rng);
    for (const std::vector<SubArc>& arcs : sections_of(arm)) {
      const ArcCircle circle = section_circle(arcs.front());
      const double kappa = arcs.front().kappa;
      if (std::abs(kappa) < 1e-7) {
        EXPECT_FALSE(circle.valid) << c;
        continue;
      }
      if (std::abs(kappa) > 1e-3) {
        EXPECT_TRUE(circle.valid) << c;
      }
      if (!circle.valid) continue;
      ++checked;
      for (const SubArc& a : arcs)
        for (int k = 0; k <= 20; ++k) {
          EXPECT_LE(circle_distance(circle, a.point(k / 20.0)), 1e-3 * circle.slack) << c;
        }
    }
  }
  EXPECT_GT(checked, cases(2000));  // most sections are curved
}

TEST(ArcCircle, TriangleBoundNeverExceedsTheKernel) {
  // Brute force: the section's distance to a triangle is the least of its sub-arcs' exact kernel
  // distances. The circle may never claim a bound above it; and it must claim one near it often,
  // or it would prune nothing.
  std::mt19937_64 rng(2013);
  int pairs = 0, tight = 0;
  for (int c = 0; c < cases(3000); ++c) {
    Arm arm = random_arm(rng);
    if (c % 7 == 0) arm.base.translation() += 50 * random_unit(rng);
    const TriangleMesh m = random_triangles_near(rng, arm, 12, c % 3 == 0 ? 0.05 : 0.3);
    for (const std::vector<SubArc>& arcs : sections_of(arm)) {
      const ArcCircle circle = section_circle(arcs.front());
      if (!circle.valid) continue;
      for (const auto& tr : m.triangles) {
        const Vec3 v[3] = {m.vertices[tr[0]], m.vertices[tr[1]], m.vertices[tr[2]]};
        const TriangleAxes ax = triangle_axes(v[0], v[1], v[2]);
        double d = std::numeric_limits<double>::infinity();
        for (const SubArc& a : arcs) d = std::min(d, distance_subarc_triangle(a, v[0], v[1], v[2]).distance);
        ++pairs;
        EXPECT_FALSE(circle_beyond_triangle(circle, v, ax, d * (1 + 1e-12) + 1e-13)) << c << " d " << d;
        tight += circle_beyond_triangle(circle, v, ax, 0.9 * d);
      }
    }
  }
  EXPECT_GT(pairs, cases(3000) * 12);
  EXPECT_GT(tight, pairs / 4);
}

TEST(ArcCircle, BoxBoundNeverExceedsAPointsDistance) {
  // Every point of a box is at least the bound from the section: checked at the corners and at
  // random interior points with the exact point–sub-arc distance.
  std::mt19937_64 rng(2014);
  std::uniform_real_distribution<double> u(0, 1);
  int boxes = 0, tight = 0;
  for (int c = 0; c < cases(3000); ++c) {
    Arm arm = random_arm(rng);
    if (c % 7 == 0) arm.base.translation() += 50 * random_unit(rng);
    const Vec3 centre = random_backbone_point(rng, arm) + (0.02 + 0.5 * u(rng)) * random_unit(rng);
    const Vec3 half(0.01 + 0.2 * u(rng), 0.01 + 0.2 * u(rng), 0.01 + 0.2 * u(rng));
    const Vec3 lo = centre - half, hi = centre + half;
    for (const std::vector<SubArc>& arcs : sections_of(arm)) {
      const ArcCircle circle = section_circle(arcs.front());
      if (!circle.valid) continue;
      const double lb = circle_box_lower_bound(circle, lo, hi);
      double least = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 58; ++k) {
        Vec3 p;
        for (int i = 0; i < 3; ++i) p[i] = k < 8 ? ((k >> i) & 1 ? hi[i] : lo[i]) : lo[i] + u(rng) * (hi[i] - lo[i]);
        for (const SubArc& a : arcs) least = std::min(least, distance_point_subarc(p, a).distance);
      }
      ++boxes;
      EXPECT_LE(lb, least * (1 + 1e-12) + 1e-13) << c;
      tight += lb > 0.5 * least;
    }
  }
  EXPECT_GT(boxes, cases(3000));
  EXPECT_GT(tight, boxes / 10);
}
