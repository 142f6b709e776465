// The exact sub-arc–triangle kernel (design note §4.1–4.3): the analytic scenarios of §6 that
// concern one section's backbone–triangle distance, and property tests against a dense
// backbone-sampling oracle (§5) with local refinement. The kernel returns the backbone distance;
// the round-model collision is distance ≤ w.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cmath>
#include <random>
#include <vector>

#include "cdecom/distance/point_subarc.h"
#include "cdecom/distance/point_triangle.h"
#include "cdecom/distance/subarc_triangle.h"
#include "kernel_test_support.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

using Tri = std::array<Vec3, 3>;

const double kR = std::sqrt(0.5);
const Vec3 kA(kR - 1, 0, kR);  // arc(45°) of the default section
const Vec3 kU(kR, 0, kR);      // outward radial direction at a
const Vec3 kV(-kR, 0, kR);     // tangent at a
const Vec3 kY(0, 1, 0);        // binormal

Arm one_section(double kappa, double s, double w = 0.1) {
  Arm arm;
  arm.sections.push_back({kappa, s, 0.0, w});
  return arm;
}

// Checks the closest pair of one kernel result (on the arc, on the triangle, |pair| = distance).
void expect_pair_consistent(const SubArc& arc, const Tri& t, const SubArcTriangleResult& r,
                            double tol) {
  EXPECT_NEAR((r.on_arc - r.on_triangle).norm(), r.distance, tol);
  EXPECT_LE(distance_point_subarc(r.on_arc, arc).distance, tol);
  EXPECT_LE(distance_point_triangle(r.on_triangle, t[0], t[1], t[2]), tol);
  EXPECT_GE(r.lambda, 0.0);
  EXPECT_LE(r.lambda, 1.0);
  EXPECT_LE((arc.point(r.lambda) - r.on_arc).norm(), tol);
}

// Minimum over the section's sub-arcs and over the given triangles, with pair checks.
SubArcTriangleResult section_distance(const Arm& arm, const std::vector<Tri>& tris) {
  SubArcTriangleResult best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const SubArc& arc : make_subarcs(arm, forward_kinematics(arm)))
    for (const Tri& t : tris) {
      const SubArcTriangleResult r = distance_subarc_triangle(arc, t[0], t[1], t[2]);
      EXPECT_TRUE(std::isfinite(r.distance));
      expect_pair_consistent(arc, t, r, 1e-13);
      if (r.distance < best.distance) best = r;
    }
  return best;
}

double section_d(const Arm& arm, const std::vector<Tri>& tris) { return section_distance(arm, tris).distance; }

Vec3 polar(double r, double deg) {  // centred polar coordinates of the default section's plane
  const double t = deg * kPi / 180;
  return Vec3(-1 + r * std::cos(t), 0, r * std::sin(t));
}

}  // namespace

// ---- §6 scenarios --------------------------------------------------------------------------------

TEST(SubArcTriangleU, U1_StraightFaceParallelToAxis) {
  const double w = 0.1;
  for (double sgn : {+1.0, -1.0}) {
    const double x0 = w + sgn * 1e-9;
    const double d = section_d(one_section(0, 1, w), {{Vec3(x0, -.5, .2), Vec3(x0, .5, .2), Vec3(x0, 0, .8)}});
    EXPECT_NEAR(d, x0, 1e-16);
    EXPECT_EQ(d > w, sgn > 0);
  }
}

TEST(SubArcTriangleU, U2_TinyCurvatureIsContinuous) {
  const double w = 0.1;
  for (double sgn : {+1.0, -1.0})
    for (double k : {1e-12, -1e-12}) {
      const double x0 = w + sgn * 1e-9;
      const Tri t{Vec3(x0, -.5, .2), Vec3(x0, .5, .2), Vec3(x0, 0, .8)};
      const double d0 = section_d(one_section(0, 1, w), {t});
      const double d = section_d(one_section(k, 1, w), {t});
      EXPECT_LE(std::abs(d - d0), 5e-13);
      EXPECT_GT(std::abs(d - d0), 0.0);  // the deflection is visible, not rounded away
      EXPECT_EQ(d > w, sgn > 0);
    }
}

TEST(SubArcTriangleU, U3_TipDeflectionAtKappa1em8) {
  const double w = 0.1, x0 = -(w + 3e-9);
  const double d = section_d(one_section(1e-8, 1, w), {{Vec3(x0, -1, -.5), Vec3(x0, 1, -.5), Vec3(x0, 0, 2.5)}});
  EXPECT_NEAR(d - w, -2e-9, 1e-15);
  EXPECT_LT(d, w);  // collide (the naive (cos θ − 1)/κ says free)
}

TEST(SubArcTriangleU, U8_TangentPlaneInteriorTangency) {
  for (double sgn : {+1.0, -1.0}) {
    const double d0 = 0.1 * (1 + sgn * 1e-9);
    // One triangle in the tangent plane with the foot a + d0·u strictly inside (no edge through
    // it, so only candidate (B) sees the minimum).
    const Vec3 c = kA + d0 * kU;
    const SubArcTriangleResult r = section_distance(
        one_section(1, kPi / 2), {{c + .3 * kV, c - .15 * kV + .26 * kY, c - .15 * kV - .26 * kY}});
    EXPECT_NEAR(r.distance, d0, 1e-14);
    EXPECT_NEAR((r.on_arc - kA).norm(), 0, 1e-7);  // a tangency: the foot is only √u-accurate
  }
}

TEST(SubArcTriangleU, U9_EdgeOnTheTorusAxis) {
  const double d = section_d(one_section(1, kPi / 2), {{Vec3(-1, -1, 0), Vec3(-1, 1, 0), Vec3(-2, 0, -1)}});
  EXPECT_NEAR(d, 1.0, 1e-14);
}

TEST(SubArcTriangleU, U10_VertexAgainstArcInterior) {
  const Vec3 q = kA + (0.1 + 1e-9) * kY;
  const SubArcTriangleResult r =
      section_distance(one_section(1, kPi / 2), {{q, q + .5 * kY + .1 * kU, q + .5 * kY - .1 * kU}});
  EXPECT_NEAR(r.distance, 0.1 + 1e-9, 1e-15);
  EXPECT_GT(r.distance, 0.1);  // free
  EXPECT_NEAR((r.on_arc - kA).norm(), 0, 1e-14);
}

TEST(SubArcTriangleU, U11_EdgeParallelToBinormal) {
  const Vec3 Q = kA + .05 * kU;
  const SubArcTriangleResult r = section_distance(one_section(1, kPi / 2), {{Q - kY, Q + kY, Q + .5 * kU}});
  EXPECT_NEAR(r.distance, 0.05, 1e-14);
  EXPECT_NEAR((r.on_arc - kA).norm(), 0, 1e-7);
}

TEST(SubArcTriangleU, U13_FaceParallelToArcPlane) {
  const double d =
      section_d(one_section(1, kPi / 2), {{Vec3(-.8, .05, .3), Vec3(.2, .05, .3), Vec3(-.3, .05, 1.3)}});
  EXPECT_NEAR(d, 0.05, 1e-14);
}

TEST(SubArcTriangleU, U14_PiercedFace) {
  const SubArcTriangleResult r =
      section_distance(one_section(1, kPi / 2), {{Vec3(-3, -1, .5), Vec3(1, -1, .5), Vec3(-1, 2, .5)}});
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_NEAR((r.on_arc - Vec3(std::cos(kPi / 6) - 1, 0, .5)).norm(), 0, 1e-14);
}

TEST(SubArcTriangleU, U15_PaperProcedureRegressions) {
  SubArcTriangleResult r = section_distance(
      one_section(1, kPi / 2), {{Vec3(-.99, .084, .98), Vec3(-.95, .1, 1.02), Vec3(-1.03, .068, 1.02)}});
  EXPECT_NEAR(r.distance, 0.0753879, 5e-8);
  EXPECT_LT(r.distance, 0.1);
  EXPECT_NEAR((r.on_arc - Vec3(-1, 0, 1)).norm(), 0, 1e-14);  // the tip, θ = 90°
  r = section_distance(one_section(1, kPi / 2), {{Vec3(-.3, .05, .7), Vec3(-1.4, .2, 0), Vec3(-.6, .5, -.9)}});
  EXPECT_NEAR(r.distance, 0.0510001, 5e-8);
  EXPECT_NEAR((r.on_arc - kA).norm(), 0, 1e-3);  // vertex to the arc near 45°
}

TEST(SubArcTriangleU, U16_ArcBeyondPi) {
  const Vec3 P(kR - 1, 0, -kR), u2(kR, 0, -kR);
  const Arm arm = one_section(1, 1.5 * kPi);
  ASSERT_EQ(make_subarcs(arm, forward_kinematics(arm)).size(), 3u);
  const double d = section_d(arm, {{P, P + .5 * u2 + .2 * kY, P + .5 * u2 - .2 * kY}});
  EXPECT_NEAR(d, 2 * std::sin(kPi / 8), 1e-14);
}

TEST(SubArcTriangleU, U17_FullAndOverfullCircle) {
  const Tri t{polar(.1, 90), polar(.1, 210), polar(.1, 330)};
  EXPECT_NEAR(section_d(one_section(1, 2 * kPi), {t}), 0.9, 1e-14);
  EXPECT_NEAR(section_d(one_section(1, 2.5 * kPi), {t}), 0.9, 1e-14);
}

TEST(SubArcTriangleU, U18_CoplanarFaces) {
  EXPECT_EQ(section_d(one_section(1, kPi / 2), {{Vec3(-.6, 0, .3), Vec3(.4, 0, .3), Vec3(-.1, 0, 1.3)}}), 0.0);
  EXPECT_NEAR(section_d(one_section(1, kPi / 2), {{polar(.5, 45), polar(.5, 165), polar(.5, 285)}}), 0.5, 1e-14);
}

TEST(SubArcTriangleU, U19_NonConvexFaceTriangulated) {
  const auto p = [](double x, double z) { return Vec3(x, .05, z); };
  const Vec3 A = p(-2, -1), B = p(-1.2, -1), C = p(-1.2, 1.2), D = p(1, 1.2), E = p(1, 2), F = p(-2, 2);
  const double d = section_d(one_section(1, kPi / 2), {{A, B, C}, {A, C, F}, {C, D, E}, {C, E, F}});
  EXPECT_NEAR(d, std::sqrt(0.0425), 1e-14);
  EXPECT_GT(d, 0.1);  // free; the convex hull would give 0.05
}

TEST(SubArcTriangleU, U20_PaperFalsePositives) {
  // Θ = 200°, w = .03: f ∩ P_i = AB crosses the annulus at −3°, round-model distance .046105.
  const Arm arm = one_section(1, 200 * kPi / 180, 0.03);
  const Vec3 A(-1.837087, 0, -.147601), B(3.996954, 0, .174497);
  const double d = section_d(arm, {{Vec3(A.x(), -1, A.z()), Vec3(2 * B.x() - A.x(), 1, 2 * B.z() - A.z()),
                                    Vec3(A.x(), 1, A.z())}});
  EXPECT_NEAR(d, 0.046105, 5e-7);
  EXPECT_GT(d, 0.03);  // free
  // #3b: the collinear part of l lies in the hole: d = .21430 > w (default section).
  const double d3b = section_d(one_section(1, kPi / 2), {{Vec3(-2.5, -1, -1), Vec3(1.5, 1, 1), Vec3(-2.5, 1, 1)}});
  EXPECT_NEAR(d3b, 0.21430, 5e-6);
  EXPECT_GT(d3b, 0.1);
}

// ---- property tests against the dense-sampling oracle ---------------------------------------------

namespace {

struct PropertyStats {
  int cases = 0;
  int zero = 0;             // crossings
  double max_refined = 0;   // max |kernel − refined oracle|
  double max_below_dh = 0;  // max (d_h − kernel) / h: must stay ≤ 1/2
};

void check_against_oracle(const SubArc& arc, const Tri& t, PropertyStats& st) {
  const SubArcTriangleResult r = distance_subarc_triangle(arc, t[0], t[1], t[2]);
  const auto f = [&](double s) { return distance_point_triangle(arc_point(arc, s), t[0], t[1], t[2]); };
  const OracleResult o = sample_and_refine(f, arc.len, 400);
  double scale = 1;
  for (const Vec3& v : t) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  scale = std::max(scale, arc.B0.cwiseAbs().maxCoeff() + arc.len);
  const double tol = 1e-12 * scale;
  ASSERT_TRUE(std::isfinite(r.distance));
  // §5: d_true ≤ d_h ≤ d_true + h/2, and the kernel is exact.
  EXPECT_LE(r.distance, o.d_h + 1e-14 * scale);
  EXPECT_GE(r.distance, o.d_h - o.h / 2 - 1e-14 * scale);
  EXPECT_NEAR(r.distance, o.refined, tol) << "kappa " << arc.kappa << " len " << arc.len;
  expect_pair_consistent(arc, t, r, 1e-13 * scale);
  ++st.cases;
  st.zero += r.distance == 0;
  st.max_refined = std::max(st.max_refined, std::abs(r.distance - o.refined));
  st.max_below_dh = std::max(st.max_below_dh, (o.d_h - r.distance) / o.h);
}

// Observed maxima, in the XML report (--gtest_output=xml).
void record(const PropertyStats& st) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", st.max_refined);
  ::testing::Test::RecordProperty("max_abs_error_vs_refined", buf);
  std::snprintf(buf, sizeof buf, "%.3g", st.max_below_dh);
  ::testing::Test::RecordProperty("max_dh_minus_kernel_over_h", buf);
  ::testing::Test::RecordProperty("crossings", st.zero);
}

Tri random_triangle_near(std::mt19937_64& rng, const SubArc& arc) {
  std::uniform_real_distribution<double> u01(0, 1), size(0.02, 1.0);
  const Vec3 c = arc_point(arc, u01(rng) * arc.len) + 0.4 * u01(rng) * random_unit(rng);
  const double s = size(rng);
  return {c + s * random_unit(rng), c + s * random_unit(rng), c + s * random_unit(rng)};
}

// A triangle whose nearest point is (about) at distance w ± 1e-6 from the backbone: a vertex on
// the tube surface with the face turned away, or a face in a plane tangent to the tube.
Tri random_triangle_on_tube(std::mt19937_64& rng, const SubArc& arc, double w) {
  std::uniform_real_distribution<double> u01(0, 1), um(-1, 1);
  const double s = u01(rng) * arc.len;
  const Vec3 p = arc_point(arc, s), t = arc_tangent(arc, s);
  Vec3 n = random_unit(rng);
  n = (n - n.dot(t) * t).normalized();
  const Vec3 b = t.cross(n);
  const double r = w + 1e-6 * um(rng);
  const Vec3 q = p + r * n;
  const double a = 0.05 + 0.5 * u01(rng);
  if (u01(rng) < 0.5) {  // tangent plane at q, spanned by t and b, around q
    const double phi = 2 * kPi * u01(rng);
    Vec3 d[3];
    for (int k = 0; k < 3; ++k) {
      const double ang = phi + 2 * kPi * k / 3;
      d[k] = a * (std::cos(ang) * t + std::sin(ang) * b);
    }
    return {q + d[0], q + d[1], q + d[2]};
  }
  // vertex at q, the rest of the face pointing outward
  return {q, q + a * (n + um(rng) * t + um(rng) * b), q + a * (n + um(rng) * t + um(rng) * b)};
}

}  // namespace

TEST(SubArcTriangleProperty, RandomTrianglesNearTheArc) {
  std::mt19937_64 rng(1234);
  PropertyStats st;
  for (int it = 0; it < 10000 && !HasFailure(); ++it) {
    const SubArc arc = random_subarc(rng);
    check_against_oracle(arc, random_triangle_near(rng, arc), st);
  }
  EXPECT_EQ(st.cases, 10000);
  EXPECT_GT(st.zero, 100);  // crossings are exercised
  EXPECT_LT(st.max_refined, 1e-12);
  EXPECT_LE(st.max_below_dh, 0.5);
  record(st);
}

TEST(SubArcTriangleProperty, TrianglesWithin1em6OfTheTube) {
  std::mt19937_64 rng(4321);
  PropertyStats st;
  for (int it = 0; it < 10000 && !HasFailure(); ++it) {
    const SubArc arc = random_subarc(rng, 0.1);
    check_against_oracle(arc, random_triangle_on_tube(rng, arc, 0.1), st);
  }
  EXPECT_EQ(st.cases, 10000);
  EXPECT_LT(st.max_refined, 1e-12);
  EXPECT_LE(st.max_below_dh, 0.5);
  record(st);
}

TEST(SubArcTriangleProperty, TinyCurvaturesAndStraight) {
  // κ ∈ {0, ±1e-12, ±1e-7} only, triangles both near the arc and on the tube.
  std::mt19937_64 rng(99);
  PropertyStats st;
  const double ks[5] = {0.0, 1e-12, -1e-12, 1e-7, -1e-7};
  std::uniform_real_distribution<double> len(0.2, 1.5), phi(-kPi, kPi);
  for (int it = 0; it < 10000 && !HasFailure(); ++it) {
    Arm arm;
    arm.base = random_frame(rng, 1.0);
    arm.sections.push_back({ks[it % 5], len(rng), phi(rng), 0.1});
    const SubArc arc = make_subarcs(arm, forward_kinematics(arm)).at(0);
    const Tri t = (it % 2) ? random_triangle_on_tube(rng, arc, 0.1) : random_triangle_near(rng, arc);
    check_against_oracle(arc, t, st);
  }
  EXPECT_EQ(st.cases, 10000);
  EXPECT_LT(st.max_refined, 1e-12);
  record(st);
}

TEST(SubArcTriangleProperty, DegenerateTriangles) {
  // Zero-area triangles (collinear, repeated vertices): (C) becomes point–segment (§4.3); and
  // slivers just above the zero-area threshold, whose plane is ill-conditioned.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  PropertyStats st;
  for (int it = 0; it < 3000 && !HasFailure(); ++it) {
    const SubArc arc = random_subarc(rng);
    Tri t = random_triangle_near(rng, arc);
    if (it % 3 == 0) t[2] = t[0] + u01(rng) * (t[1] - t[0]);  // collinear
    else if (it % 3 == 1) t[2] = t[1];                          // repeated vertex
    else t[2] = t[0] + u01(rng) * (t[1] - t[0]) + (it % 2 ? 1e-9 : 1e-12) * random_unit(rng);  // sliver
    check_against_oracle(arc, t, st);
  }
  EXPECT_LT(st.max_refined, 1e-12);
  record(st);
}

TEST(SubArcTriangleProperty, RigidMotionInvariance) {
  // The same arm and triangle moved by a random rigid motion (translations up to 100 m): the
  // distance is unchanged up to rounding at the scene scale.
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> len(0.2, 1.5), phi(-kPi, kPi);
  double max_diff = 0;
  for (int it = 0; it < 2000 && !HasFailure(); ++it) {
    Arm arm;
    arm.base = random_frame(rng, 1.0);
    arm.sections.push_back({random_kappa(rng), len(rng), phi(rng), 0.1});
    const std::vector<SubArc> subs = make_subarcs(arm, forward_kinematics(arm));
    const Tri t = random_triangle_near(rng, subs[0]);
    const Frame g = random_frame(rng, 100.0);
    Arm moved = arm;
    moved.base = g * arm.base;
    const std::vector<SubArc> subs2 = make_subarcs(moved, forward_kinematics(moved));
    const Tri t2{g * t[0], g * t[1], g * t[2]};
    for (std::size_t j = 0; j < subs.size(); ++j) {
      const double d1 = distance_subarc_triangle(subs[j], t[0], t[1], t[2]).distance;
      const double d2 = distance_subarc_triangle(subs2[j], t2[0], t2[1], t2[2]).distance;
      EXPECT_NEAR(d1, d2, 1e-12 * (1 + g.translation().norm()));
      max_diff = std::max(max_diff, std::abs(d1 - d2));
    }
  }
  EXPECT_GT(max_diff, 0.0);  // the motion really changed the floating-point inputs
}
