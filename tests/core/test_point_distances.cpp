// Point–triangle (Ericson region test, zero-area triangles) and point–sub-arc (design note §2)
// distances against brute-force sampling and analytic values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "cdecom/distance/point_subarc.h"
#include "cdecom/distance/point_triangle.h"
#include "kernel_test_support.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

// Brute force: minimum over a barycentric lattice with n steps per side (covering radius ≤ diam/n).
double brute_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      best = std::min(best, (p - (a + u * (b - a) + v * (c - a))).norm());
    }
  return best;
}

// q is the projection of p onto the convex triangle iff q ∈ T and (p − q)·(x − q) ≤ 0 at the
// vertices x: an exact optimality certificate.
void expect_projection(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& q,
                       double tol) {
  const double scale = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm(), 1e-300});
  for (const Vec3* x : {&a, &b, &c}) EXPECT_LE((p - q).dot(*x - q), tol * scale * (1 + (p - q).norm()));
  // Membership: q is a convex combination of the vertices (checked in the least-squares sense).
  Eigen::Matrix<double, 3, 2> E;
  E << b - a, c - a;
  const Eigen::Vector2d uv = E.colPivHouseholderQr().solve(q - a);
  const Vec3 back = a + E * uv;
  EXPECT_LE((back - q).norm(), tol * scale);
  if (std::abs((b - a).cross(c - a).norm()) > 1e-6 * scale * scale) {
    EXPECT_GE(uv[0], -tol);
    EXPECT_GE(uv[1], -tol);
    EXPECT_LE(uv[0] + uv[1], 1 + tol);
  }
}

}  // namespace

TEST(PointTriangle, AnalyticRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR((closest_point_triangle(Vec3(0.2, 0.3, 5), a, b, c) - Vec3(0.2, 0.3, 0)).norm(), 0,
              1e-16);  // face
  EXPECT_EQ(closest_point_triangle(Vec3(-1, -1, 1), a, b, c), a);                      // vertex A
  EXPECT_EQ(closest_point_triangle(Vec3(3, -1, 0), a, b, c), b);                       // vertex B
  EXPECT_EQ(closest_point_triangle(Vec3(-1, 3, 0), a, b, c), c);                       // vertex C
  EXPECT_EQ(closest_point_triangle(Vec3(0.5, -2, 1), a, b, c), Vec3(0.5, 0, 0));       // edge AB
  EXPECT_EQ(closest_point_triangle(Vec3(-2, 0.25, 0), a, b, c), Vec3(0, 0.25, 0));     // edge AC
  EXPECT_NEAR((closest_point_triangle(Vec3(1, 1, 0), a, b, c) - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-16);
  EXPECT_DOUBLE_EQ(distance_point_triangle(Vec3(1, 1, 1), a, b, c), std::sqrt(0.5 + 1));
}

TEST(PointTriangle, ZeroAreaTriangles) {
  // Collinear: the closest point is on the longest edge [a, c] although b is in between.
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  EXPECT_NEAR((closest_point_triangle(Vec3(1.5, 1, 0), a, b, c) - Vec3(1.5, 0, 0)).norm(), 0, 1e-16);
  EXPECT_NEAR((closest_point_triangle(Vec3(1.5, 1, 0), b, c, a) - Vec3(1.5, 0, 0)).norm(), 0, 1e-16);
  EXPECT_NEAR((closest_point_triangle(Vec3(1.5, 1, 0), c, a, b) - Vec3(1.5, 0, 0)).norm(), 0, 1e-16);
  EXPECT_EQ(closest_point_triangle(Vec3(3, 1, 0), a, b, c), c);
  // Two coincident vertices: a segment.
  EXPECT_NEAR((closest_point_triangle(Vec3(0.5, 0, 3), a, a, b) - Vec3(0.5, 0, 0)).norm(), 0, 1e-16);
  // All three coincident: a point. Results must be finite (no 0/0).
  const Vec3 q = closest_point_triangle(Vec3(1, 2, 3), b, b, b);
  EXPECT_EQ(q, b);
  // Nearly collinear (area ~ 1e-20): still on the triangle and optimal.
  const Vec3 d(1, 1e-20, 0);
  const Vec3 p(0.7, 0.4, -0.2);
  const Vec3 r = closest_point_triangle(p, a, d, c);
  EXPECT_NEAR((r - Vec3(0.7, 0, 0)).norm(), 0, 1e-15);
}

TEST(PointTriangle, RandomAgainstBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  double max_err = 0;
  for (int it = 0; it < 2000; ++it) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 p = 1.5 * Vec3(u(rng), u(rng), u(rng));
    const int n = 100;
    const double diam = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    const double brute = brute_point_triangle(p, a, b, c, n);
    const Vec3 q = closest_point_triangle(p, a, b, c);
    const double d = (p - q).norm();
    // d ≤ brute (exact minimum) and brute ≤ d + covering radius of the lattice.
    EXPECT_LE(d, brute + 1e-15);
    EXPECT_GE(d, brute - diam / n);
    max_err = std::max(max_err, brute - d);
    expect_projection(p, a, b, c, q, 1e-12);
  }
  EXPECT_GT(max_err, 0.0);  // the lattice is coarser than the exact answer somewhere
}

TEST(PointTriangle, RandomProjectionCertificate) {
  // 20 000 random cases including nearly degenerate (sliver) triangles.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> pick(0, 3);
  for (int it = 0; it < 20000; ++it) {
    Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    if (pick(rng) == 0) c = a + 0.37 * (b - a) + 1e-9 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 p = 2 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 q = closest_point_triangle(p, a, b, c);
    expect_projection(p, a, b, c, q, 1e-12);
  }
}

// ---- point–sub-arc ----------------------------------------------------------------------------

namespace {

void check_point_subarc(const Vec3& p, const SubArc& arc, double* max_err) {
  const PointSubArcResult r = distance_point_subarc(p, arc);
  const auto f = [&](double s) { return (p - arc_point(arc, s)).norm(); };
  const OracleResult o = sample_and_refine(f, arc.len, 400);
  const double scale = 1 + p.norm() + arc.len;
  ASSERT_TRUE(std::isfinite(r.distance));
  EXPECT_LE(r.distance, o.d_h + 1e-14 * scale);
  EXPECT_GE(r.distance, o.d_h - o.h / 2 - 1e-14 * scale);
  EXPECT_NEAR(r.distance, o.refined, 1e-12 * scale);
  // The closest pair is consistent.
  EXPECT_GE(r.sigma, 0.0);
  EXPECT_LE(r.sigma, arc.len);
  EXPECT_NEAR((r.on_arc - arc_point(arc, r.sigma)).norm(), 0, 1e-14 * scale);
  EXPECT_NEAR((p - r.on_arc).norm(), r.distance, 1e-14 * scale);
  *max_err = std::max(*max_err, std::abs(r.distance - o.refined));
}

}  // namespace

TEST(PointSubArc, AnalyticQuarterCircle) {
  // κ = 1, ℓ = π/2 (one sub-arc): the circle has centre (−1, 0, 0) and radius 1.
  Arm arm;
  arm.sections.push_back({1.0, kPi / 2, 0.0, 0.1});
  const SubArc arc = make_subarcs(arm, forward_kinematics(arm)).at(0);
  const Vec3 centre(-1, 0, 0), u45(std::sqrt(0.5), 0, std::sqrt(0.5));
  // Radially outside at 45°, with a binormal offset.
  PointSubArcResult r = distance_point_subarc(centre + 1.3 * u45 + Vec3(0, 0.4, 0), arc);
  EXPECT_NEAR(r.distance, std::hypot(0.3, 0.4), 1e-15);
  EXPECT_NEAR(r.sigma, kPi / 4, 1e-15);
  // Inside the circle (towards the axis).
  r = distance_point_subarc(centre + 0.25 * u45, arc);
  EXPECT_NEAR(r.distance, 0.75, 1e-15);
  // On the axis: every arc point is at sqrt(r² + b²).
  r = distance_point_subarc(centre + Vec3(0, 0.5, 0), arc);
  EXPECT_NEAR(r.distance, std::sqrt(1.25), 1e-15);
  // Behind the axis (g < 0): nearest is an endpoint.
  r = distance_point_subarc(Vec3(-1.5, 0, -0.5), arc);
  EXPECT_NEAR(r.distance, std::min(std::hypot(1.5, 0.5), std::hypot(0.5, 1.5)), 1e-15);
  // U21: polar (0.3, 225°), distance 1.2305544 (to the endpoint (0,0,0)).
  r = distance_point_subarc(Vec3(-1.212132034355964, 0, -0.212132034355964), arc);
  EXPECT_NEAR(r.distance, 1.2305544, 1e-7);
}

TEST(PointSubArc, StraightAndTinyCurvature) {
  // κ = 0, ℓ = 1 along z: distance to the segment.
  for (double k : {0.0, 1e-12, -1e-12, 1e-7, -1e-7}) {
    Arm arm;
    arm.sections.push_back({k, 1.0, 0.0, 0.1});
    const SubArc arc = make_subarcs(arm, forward_kinematics(arm)).at(0);
    // Lateral offset 0.1002 at z = 0.5: the tip deflection (−κ/2 at σ = 1) shifts it by κσ²/2.
    const PointSubArcResult r = distance_point_subarc(Vec3(0.1002, 0, 0.5), arc);
    const double expect = 0.1002 + k * 0.125;  // x(σ) = −κσ²/2 to first order; foot moves by O(κ²)
    EXPECT_NEAR(r.distance, expect, 1e-15) << "kappa " << k;
    EXPECT_NEAR(r.sigma, 0.5, 1e-6);
  }
}

TEST(PointSubArc, RandomAgainstDenseSampling) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1, 1), uf(0, 1);
  double max_err = 0;
  int near_axis = 0, behind_axis = 0;
  for (int it = 0; it < 10000; ++it) {
    const SubArc arc = random_subarc(rng);
    Vec3 p;
    const int mode = it % 4;
    if (mode == 0) {
      p = arc.B0 + 1.5 * Vec3(u(rng), u(rng), u(rng));  // generic
    } else if (mode == 1 && std::abs(arc.kappa) > 1e-3) {
      // Near or on the torus axis (through the centre B0 − x/κ along y), including g ≤ 0.
      const Vec3 x = arc.f0.linear().col(0), y = arc.f0.linear().col(1);
      p = arc.B0 - x / arc.kappa + (1e-9 * u(rng) / arc.kappa) * x + u(rng) * y;
      ++near_axis;
    } else if (mode == 2 && std::abs(arc.kappa) > 1e-3) {
      // Behind the axis: g = 1 + κa ≤ 0.
      const Vec3 x = arc.f0.linear().col(0), y = arc.f0.linear().col(1), z = arc.f0.linear().col(2);
      p = arc.B0 - (1 + uf(rng)) * x / arc.kappa + u(rng) * y + u(rng) * z;
      ++behind_axis;
    } else {
      // Close to the backbone (within 1e-6 of a tube of radius 0.1).
      const double s = uf(rng) * arc.len;
      const Vec3 t = arc_tangent(arc, s);
      Vec3 n = random_unit(rng);
      n = (n - n.dot(t) * t).normalized();
      p = arc_point(arc, s) + (0.1 + 1e-6 * u(rng)) * n;
    }
    check_point_subarc(p, arc, &max_err);
    if (HasFailure()) break;
  }
  EXPECT_LT(max_err, 1e-12);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", max_err);
  RecordProperty("max_abs_error_vs_refined", buf);
  EXPECT_GT(near_axis, 500);     // |g| ≤ 1e-9: the axis neighbourhood is exercised
  EXPECT_GT(behind_axis, 500);   // g ≤ 0: only the endpoints are candidates
}
