// The exact sub-arc–sub-arc kernel (motion-and-planning.md §4): analytic scenarios with known
// distances (parallel segments, coplanar concentric arcs, crossing arcs, a segment on an arc's axis)
// and a property test over random pairs, many near-degenerate, against dense sampling of A with the
// exact point–sub-arc distance to B (a certified bracket: the sampled minimum minus h/2 is a lower
// bound, the refined value an upper bound).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cdecom/distance/point_subarc.h"
#include "cdecom/distance/subarc_subarc.h"
#include "kernel_test_support.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

Frame frame_of(const Vec3& origin, const Vec3& x, const Vec3& y, const Vec3& z) {
  Frame F = Frame::Identity();
  F.linear().col(0) = x, F.linear().col(1) = y, F.linear().col(2) = z;
  F.translation() = origin;
  return F;
}

// Sub-arc of radius R (κ = 1/R) on the circle about the origin in the xz-plane, from angle φ0
// (measured from +x toward +z) over bend θ ≤ 90°.
SubArc circle_arc(double R, double phi0, double theta) {
  const Vec3 x(std::cos(phi0), 0, std::sin(phi0)), z(-std::sin(phi0), 0, std::cos(phi0));
  return make_subarc(frame_of(R * x, x, Vec3(0, -1, 0), z), 1 / R, R * theta, 0);
}

SubArc segment(const Vec3& a, const Vec3& dir, double len) {
  Vec3 z = dir.normalized();
  Vec3 x = z.unitOrthogonal();
  return make_subarc(frame_of(a, x, z.cross(x), z), 0.0, len, 0);
}

// The closest pair lies on the two backbones and realises the distance.
void expect_pair_valid(const SubArc& a, const SubArc& b, const SubArcSubArcResult& r) {
  const double tol = 1e-12 * (1 + r.on_a.norm() + r.on_b.norm());
  EXPECT_NEAR((r.on_a - r.on_b).norm(), r.distance, tol);
  EXPECT_LE(distance_point_subarc(r.on_a, a).distance, tol);
  EXPECT_LE(distance_point_subarc(r.on_b, b).distance, tol);
  EXPECT_NEAR((arc_point(a, r.sigma_a) - r.on_a).norm(), 0, 1e-9);
  EXPECT_NEAR((arc_point(b, r.sigma_b) - r.on_b).norm(), 0, 1e-9);
}

TEST(SubArcSubArc, ParallelSegmentsAtKnownGap) {
  for (double gap : {0.0, 1e-9, 0.01, 0.3}) {
    const SubArc a = segment(Vec3(0, 0, 0), Vec3(0, 0, 1), 1.0);
    const SubArc b = segment(Vec3(gap, 0, 0.3), Vec3(0, 0, 1), 1.0);
    const auto r = distance_subarc_subarc(a, b);
    EXPECT_NEAR(r.distance, gap, 1e-15) << gap;
    expect_pair_valid(a, b, r);
  }
  // Antiparallel, overlapping in z by 0.2: still the gap.
  const auto r = distance_subarc_subarc(segment(Vec3(0, 0, 0), Vec3(0, 0, 1), 1.0),
                                        segment(Vec3(0, 0.05, 1.2), Vec3(0, 0, -1), 0.4));
  EXPECT_NEAR(r.distance, 0.05, 1e-15);
}

TEST(SubArcSubArc, SkewSegmentsPerpendicular) {
  // x-axis segment at z = 0 and y-direction segment at z = 0.25 crossing above x = 0.5.
  const SubArc a = segment(Vec3(0, 0, 0), Vec3(1, 0, 0), 1.0);
  const SubArc b = segment(Vec3(0.5, -1, 0.25), Vec3(0, 1, 0), 2.0);
  const auto r = distance_subarc_subarc(a, b);
  EXPECT_NEAR(r.distance, 0.25, 1e-15);
  EXPECT_NEAR(r.on_a.x(), 0.5, 1e-12);
  expect_pair_valid(a, b, r);
}

TEST(SubArcSubArc, CoplanarConcentricArcs) {
  // Overlapping angular ranges: |R1 − R2|.
  const SubArc a = circle_arc(1.0, 0.1, 1.2), b = circle_arc(0.7, 0.5, 1.0);
  auto r = distance_subarc_subarc(a, b);
  EXPECT_NEAR(r.distance, 0.3, 1e-14);
  expect_pair_valid(a, b, r);
  // Equal radii, overlapping: the arcs coincide there.
  r = distance_subarc_subarc(circle_arc(1.0, 0.0, 1.0), circle_arc(1.0, 0.4, 1.0));
  EXPECT_NEAR(r.distance, 0.0, 1e-15);
  // Disjoint ranges [0, 0.5] and [1.0, 1.5] rad, radii 1 and 0.8: nearest ends at angle 0.5 and 1.0,
  // law of cosines.
  r = distance_subarc_subarc(circle_arc(1.0, 0.0, 0.5), circle_arc(0.8, 1.0, 0.5));
  EXPECT_NEAR(r.distance, std::sqrt(1 + 0.64 - 1.6 * std::cos(0.5)), 1e-14);
}

TEST(SubArcSubArc, ArcsCrossingAtAPoint) {
  // a: the unit circle in the xz-plane around angle 0, through (1, 0, 0) with tangent +z.
  // b: the unit circle in the xy-plane centred at (2, 0, 0), b(σ) = (2 − cos(σ − 0.4), sin(σ − 0.4), 0),
  // through (1, 0, 0) at σ = 0.4 with tangent +y: the two cross transversally there.
  const SubArc a = circle_arc(1.0, -0.6, 1.2);
  const double s0 = -0.4;
  const SubArc b = make_subarc(frame_of(Vec3(2 - std::cos(s0), std::sin(s0), 0), Vec3(-std::cos(s0), std::sin(s0), 0),
                                        Vec3(0, 0, -1), Vec3(std::sin(s0), std::cos(s0), 0)),
                               1.0, 0.8, 0);
  ASSERT_NEAR((arc_point(b, 0.4) - Vec3(1, 0, 0)).norm(), 0, 1e-14);
  auto r = distance_subarc_subarc(a, b);
  EXPECT_LE(r.distance, 1e-15);
  EXPECT_NEAR((r.on_a - Vec3(1, 0, 0)).norm(), 0, 1e-7);
  // Lifted by h along x (the common normal of the two tangents z and y at the crossing): the
  // circles' nearest pair is then the lifted crossing, at distance h (both bend away from it).
  for (double h : {1e-8, 1e-3}) {
    SubArc bl = b;
    Frame F = b.f0;
    F.translation() += Vec3(-h, 0, 0);
    bl = make_subarc(F, 1.0, 0.8, 0);
    r = distance_subarc_subarc(a, bl);
    EXPECT_NEAR(r.distance, h, 1e-15 + 1e-12 * h) << h;
    expect_pair_valid(a, bl, r);
  }
}

TEST(SubArcSubArc, SegmentOnTheArcsAxis) {
  // Every point of the axis is equidistant from the whole circle: √(R² + h²) at height h.
  const SubArc a = circle_arc(0.8, 0.2, 1.3);
  const SubArc b = segment(Vec3(0, 0.5, 0), Vec3(0, 1, 0), 1.0);
  const auto r = distance_subarc_subarc(a, b);
  EXPECT_NEAR(r.distance, std::sqrt(0.64 + 0.25), 1e-14);
  expect_pair_valid(a, b, r);
}

TEST(SubArcSubArc, TinyCurvatureIsContinuousWithStraight) {
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const SubArc b = segment(Vec3(0.2, -0.5, 0.5), Vec3(0, 1, 0), 1.0);
  const double d0 = distance_subarc_subarc(make_subarc(frame_of(Vec3::Zero(), x, y, z), 0.0, 1.0, 0), b).distance;
  for (double k : {1e-12, -1e-12, 1e-7}) {
    const double dk = distance_subarc_subarc(make_subarc(frame_of(Vec3::Zero(), x, y, z), k, 1.0, 0), b).distance;
    EXPECT_NEAR(dk, d0, 2 * std::abs(k) + 1e-15) << k;  // the arc deviates by ≤ κℓ²/2 from the chord
  }
  EXPECT_NEAR(d0, 0.2, 1e-15);
}

// Random pairs, a third of them near-degenerate: nearly parallel straight or coplanar pairs, or B a
// perturbed copy of A (near-coincident, concentric), or B shifted to near contact.
SubArc perturbed(const SubArc& a, std::mt19937_64& rng, double scale, double dk) {
  Frame F = a.f0;
  F.translation() += scale * random_unit(rng);
  const Eigen::AngleAxisd rot(scale * std::uniform_real_distribution<double>(-1, 1)(rng), random_unit(rng));
  F.linear() = rot.toRotationMatrix() * F.linear();
  double len = a.len * (1 + std::uniform_real_distribution<double>(-0.5, 0.5)(rng));
  const double k = a.kappa + dk;
  if (std::abs(k) * len > kPi / 2) len = 0.99 * kPi / 2 / std::abs(k);
  return make_subarc(F, k, len, 0);
}

TEST(SubArcSubArc, PropertyAgainstDenseSampling) {
  std::mt19937_64 rng(20261215);
  std::uniform_int_distribution<int> kind(0, 5);
  int n_pairs = 0, truncated = 0;
  const int n = 12000;
  for (int it = 0; it < n; ++it) {
    const SubArc a = random_subarc(rng);
    SubArc b;
    switch (kind(rng)) {
      case 0: b = perturbed(a, rng, 1e-9, 0); break;              // near-coincident
      case 1: b = perturbed(a, rng, 1e-3, 1e-3); break;           // near-parallel / concentric
      case 2: b = perturbed(a, rng, 0.3, 0); break;               // same curvature, moved
      default: b = random_subarc(rng); break;
    }
    const auto r = distance_subarc_subarc(a, b);
    truncated += r.truncated;
    const auto f = [&](double s) { return distance_point_subarc(arc_point(a, s), b).distance; };
    const int samples = 2000;
    const OracleResult o = sample_and_refine(f, a.len, samples);
    const double tol = 1e-12;
    // The kernel never exceeds a realised distance, and never undercuts the certified lower bound.
    ASSERT_LE(r.distance, o.refined + tol) << "pair " << it;
    ASSERT_GE(r.distance, o.d_h - 0.5 * o.h - tol) << "pair " << it;
    // Refined sampling should reach the same value up to its own resolution.
    EXPECT_NEAR(r.distance, o.refined, 1e-12) << "pair " << it;
    expect_pair_valid(a, b, r);
    ++n_pairs;
  }
  EXPECT_EQ(truncated, 0);
  EXPECT_EQ(n_pairs, n);
}

// Adjacent sections at their joint J: A ends at J, B lies on the next section's circle, which
// passes through J, from arc length d past it. A's end on B's circle makes the critical-point
// polynomial of A against B vanish to high order at λ = 1 (the kernel then takes the other
// orientation); both argument orders must agree with dense sampling and with each other.
TEST(SubArcSubArc, PropertyAtAJointAgainstDenseSampling) {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(0, 1);
  int structural = 0;
  const int n = 3000;
  for (int it = 0; it < n; ++it) {
    const SubArc a = random_subarc(rng);
    Frame joint = a.f0 * arc_transform(a.kappa, a.len);
    joint.linear() = joint.linear() * Eigen::AngleAxisd(kPi * (2 * u(rng) - 1), Vec3::UnitZ()).toRotationMatrix();
    const double k = random_kappa(rng), len = std::min(0.2 + 1.3 * u(rng), 0.99 * kPi / 2 / std::max(std::abs(k), 1e-300));
    const double d = (0.001 + 0.5 * u(rng)) * len;
    const SubArc b = make_subarc(joint * arc_transform(k, d), k, len - d, 0);
    double c[13], m[13];
    subarc_circle_critical_poly(a, b, c, m);
    structural += std::abs(c[11]) <= 32 * 0x1p-53 * m[11] && std::abs(c[12]) <= 32 * 0x1p-53 * m[12];
    const auto r = distance_subarc_subarc(a, b), q = distance_subarc_subarc(b, a);
    EXPECT_FALSE(r.truncated || q.truncated) << "pair " << it;
    const auto f = [&](double s) { return distance_point_subarc(arc_point(a, s), b).distance; };
    const OracleResult o = sample_and_refine(f, a.len, 2000);
    const double tol = 1e-12;
    ASSERT_LE(r.distance, o.refined + tol) << "pair " << it;
    ASSERT_GE(r.distance, o.d_h - 0.5 * o.h - tol) << "pair " << it;
    EXPECT_NEAR(r.distance, o.refined, 1e-12) << "pair " << it;
    EXPECT_NEAR(q.distance, r.distance, 1e-13) << "pair " << it;
    expect_pair_valid(a, b, r);
    expect_pair_valid(b, a, q);
  }
  // The data reach the case this test is for: a (near-)double root at A's end in most pairs.
  EXPECT_GT(structural, n / 2);
}

}  // namespace
