// The oracle on design note §6 scenarios with analytic answers, both cap models: verdicts, certified
// brackets that contain the known separation, refinement down to 1e-9, containment, preconditions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "cdecom/error.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/procedural.h"
#include "test_geometry.h"

namespace cdecom {
namespace {

using test::arm_of;
using test::default_arm;
using test::kPi;
using test::soup;

OracleOptions tight() {
  OracleOptions o;
  o.tolerance_abs = 1e-12;
  o.tolerance_rel = 1e-9;
  return o;
}

// Expects a certified verdict and a bracket [lo, hi] containing `sep` that is at most `width` wide.
void expect_oracle(const TriangleMesh& mesh, const Arm& arm, CapModel caps, Verdict v, double sep, double width,
                   bool closed = false) {
  const Oracle oracle(mesh, closed);
  const OracleResult r = oracle.evaluate(arm, caps, tight());
  EXPECT_EQ(r.verdict, v) << to_string(caps) << " lo " << r.lo << " hi " << r.hi;
  EXPECT_LE(r.lo, sep) << to_string(caps);
  EXPECT_GE(r.hi, sep) << to_string(caps);
  EXPECT_LE(r.hi - r.lo, width) << to_string(caps);
}

TEST(OracleAnalytic, U6FlatEndDiscAgainstRoundHemisphere) {
  const Arm arm = arm_of({{0.0, 1.0, 0.0, 0.1}});
  auto face = [](double d) { return soup({{Vec3(-1, -1, 1 + d), Vec3(1, -1, 1 + d), Vec3(0, 2, 1 + d)}}); };
  expect_oracle(face(0.05), arm, CapModel::round, Verdict::collide, 0, 0);
  expect_oracle(face(0.05), arm, CapModel::flat, Verdict::free, 0.05, 1e-9);
  expect_oracle(face(-0.05), arm, CapModel::round, Verdict::collide, 0, 0);
  expect_oracle(face(-0.05), arm, CapModel::flat, Verdict::collide, 0, 0);
}

TEST(OracleAnalytic, U7TiltedPlaneCuttingTheRim) {
  const Arm arm = arm_of({{0.0, 1.0, 0.0, 0.1}});
  auto face = [](double c) { return soup({{Vec3(-1, -1, c + 1), Vec3(1, -1, c - 1), Vec3(0, 2, c)}}); };
  expect_oracle(face(1.07), arm, CapModel::round, Verdict::collide, 0, 0);
  expect_oracle(face(1.07), arm, CapModel::flat, Verdict::collide, 0, 0);
  expect_oracle(face(1.12), arm, CapModel::round, Verdict::collide, 0, 0);
  // The rim point (0.1, 0, 1) is nearest the plane x + z = 1.12: (1.12 − 1.1)/√2.
  expect_oracle(face(1.12), arm, CapModel::flat, Verdict::free, 0.02 / std::sqrt(2.0), 1e-9);
}

TEST(OracleAnalytic, U12FacesBelowTheBaseAndBeyondTheTip) {
  const TriangleMesh below = soup({{Vec3(-1, -1, -.05), Vec3(1, -1, -.05), Vec3(0, 2, -.05)}});
  const TriangleMesh beyond = soup({{Vec3(-1.05, -1, .5), Vec3(-1.05, 1, .5), Vec3(-1.05, 0, 2)}});
  for (const TriangleMesh* m : {&below, &beyond}) {
    expect_oracle(*m, default_arm(), CapModel::round, Verdict::collide, 0, 0);
    expect_oracle(*m, default_arm(), CapModel::flat, Verdict::free, 0.05, 1e-9);
  }
}

TEST(OracleAnalytic, U22RadiusStepAtAJoint) {
  const Arm arm = arm_of({{0.0, 1.0, 0.0, 0.2}, {0.0, 1.0, 0.0, 0.1}});
  const TriangleMesh face = soup({{Vec3(.12, -.05, 1.05), Vec3(.3, -.05, 1.05), Vec3(.12, .05, 1.05)}});
  expect_oracle(face, arm, CapModel::round, Verdict::collide, 0, 0);
  // Flat: 0.02 radially from section 2's side (section 1's cap plane z = 1 is 0.05 away).
  expect_oracle(face, arm, CapModel::flat, Verdict::free, 0.02, 1e-9);
}

TEST(OracleAnalytic, U16ArcBeyondPiNearestAtBothEnds) {
  const Arm arm = arm_of({{1.0, 1.5 * kPi, 0.0, 0.1}});
  const double r = std::sqrt(0.5);
  const Vec3 P(r - 1, 0, -r), u(r, 0, -r), y(0, 1, 0);
  const TriangleMesh face = soup({{P, P + .5 * u + .2 * y, P + .5 * u - .2 * y}});
  expect_oracle(face, arm, CapModel::round, Verdict::free, 2 * std::sin(kPi / 8) - 0.1, 1e-9);
}

TEST(OracleAnalytic, U23ContainmentAndSmallInnerFace) {
  const TriangleMesh box = make_box(Vec3(-5, -5, -5), Vec3(5, 5, 5));
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const Oracle closed(box, true);
    const OracleResult r = closed.evaluate(default_arm(), caps);
    EXPECT_EQ(r.verdict, Verdict::collide);
    EXPECT_TRUE(r.contained);
    // The same surface as an open mesh: free, 5 − (max reach) away; only containment made it collide.
    const Oracle open(box, false);
    EXPECT_EQ(open.evaluate(default_arm(), caps).verdict, Verdict::free);
  }
  const double r = std::sqrt(0.5);
  const Vec3 a(r - 1, 0, r);
  const TriangleMesh inner =
      soup({{a + Vec3(.01, 0, 0), a + Vec3(0, .01, 0), a + Vec3(0, 0, .01)}});
  expect_oracle(inner, default_arm(), CapModel::round, Verdict::collide, 0, 0);
  expect_oracle(inner, default_arm(), CapModel::flat, Verdict::collide, 0, 0);
  EXPECT_THROW(Oracle(soup({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}}), true), std::invalid_argument);
}

// U1 and U3: separations and penetrations of 1e-9 and 2e-9 are resolved, both cap models.
TEST(OracleRefinement, U1FaceParallelToTheAxisOneNanometreAway) {
  const Arm arm = arm_of({{0.0, 1.0, 0.0, 0.1}});
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    for (double sign : {1.0, -1.0}) {
      const double x0 = 0.1 + sign * 1e-9;
      const Oracle oracle(soup({{Vec3(x0, -.5, .2), Vec3(x0, .5, .2), Vec3(x0, 0, .8)}}), false);
      OracleOptions o = tight();
      o.stop_at_collision = false;
      const OracleResult r = oracle.evaluate(arm, caps, o);
      EXPECT_EQ(r.verdict, sign > 0 ? Verdict::free : Verdict::collide) << to_string(caps);
      EXPECT_LE(r.clearance_lo, sign * 1e-9);
      EXPECT_GE(r.clearance_hi, sign * 1e-9);
      EXPECT_LE(r.clearance_hi - r.clearance_lo, 1e-10);
    }
  }
}

TEST(OracleRefinement, U3TinyCurvaturePenetration) {
  const Arm arm = arm_of({{1e-8, 1.0, 0.0, 0.1}});
  const double x0 = -(0.1 + 3e-9);
  const Oracle oracle(soup({{Vec3(x0, -1, -.5), Vec3(x0, 1, -.5), Vec3(x0, 0, 2.5)}}), false);
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    OracleOptions o = tight();
    o.stop_at_collision = false;
    const OracleResult r = oracle.evaluate(arm, caps, o);
    EXPECT_EQ(r.verdict, Verdict::collide) << to_string(caps);
    EXPECT_LE(r.clearance_lo, -2e-9 + 1e-15);
    EXPECT_GE(r.clearance_hi, -2e-9 - 1e-15);
    EXPECT_LE(r.clearance_hi - r.clearance_lo, 1e-10);
    // The same face 1e-9 farther than the tip deflection: free.
    const double x1 = -(0.1 + 5e-9 + 1e-9);
    const Oracle far(soup({{Vec3(x1, -1, -.5), Vec3(x1, 1, -.5), Vec3(x1, 0, 2.5)}}), false);
    const OracleResult f = far.evaluate(arm, caps, tight());
    EXPECT_EQ(f.verdict, Verdict::free) << to_string(caps);
    EXPECT_LE(f.lo, 1e-9 + 1e-15);
    EXPECT_GE(f.hi, 1e-9 - 1e-15);
  }
}

TEST(OracleRefinement, DecisionOnlyStopsEarlierWithTheSameVerdict) {
  // U10: a vertex 1e-6 beyond the tube, against the arc interior (a quadratic minimum).
  const double r = std::sqrt(0.5);
  const Vec3 a(r - 1, 0, r), u(r, 0, r), y(0, 1, 0), q = a + (0.1 + 1e-6) * y;
  const Oracle oracle(soup({{q, q + .5 * y + .1 * u, q + .5 * y - .1 * u}}), false);
  OracleOptions d;
  d.decision_only = true;
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const OracleResult fast = oracle.evaluate(default_arm(), caps, d), full = oracle.evaluate(default_arm(), caps, tight());
    EXPECT_EQ(fast.verdict, Verdict::free);
    EXPECT_EQ(full.verdict, Verdict::free);
    EXPECT_LE(fast.samples, full.samples);
    EXPECT_LE(fast.lo, 1e-6);
    EXPECT_GE(fast.hi, 1e-6);
    EXPECT_LE(full.lo, 1e-6);
    EXPECT_GE(full.hi, 1e-6);
    EXPECT_LE(full.hi - full.lo, 1e-11);
  }
}

TEST(OracleRefinement, TouchingExactlyIsUnresolvedWithinTheBudget) {
  // A face exactly at distance w: neither side can be certified.
  const Arm arm = arm_of({{0.0, 1.0, 0.0, 0.125}});
  const Oracle oracle(soup({{Vec3(0.125, -.5, .2), Vec3(0.125, .5, .2), Vec3(0.125, 0, .8)}}), false);
  OracleOptions o;
  o.max_samples = 20000;
  const OracleResult r = oracle.evaluate(arm, CapModel::round, o);
  EXPECT_EQ(r.verdict, Verdict::unresolved);
  EXPECT_LE(r.lo, 0);
  EXPECT_LE(r.hi, 1e-12);
}

TEST(Oracle, DeterministicAndValidatesTheArm) {
  const TriangleMesh sphere = make_sphere(Vec3(0.3, 0, 0.6), 0.2, 24, 12);
  const Oracle oracle(sphere, true);
  const Arm arm = arm_of({{2.0, 0.4, 0.3, 0.05}, {-3.0, 0.3, 1.0, 0.04}});
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const OracleResult a = oracle.evaluate(arm, caps), b = oracle.evaluate(arm, caps);
    EXPECT_EQ(a.verdict, b.verdict);
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
    EXPECT_EQ(a.samples, b.samples);
  }
  // U21: |κ|w ≥ 1 is a precondition error with flat caps, and well defined with round caps.
  const Arm spindle = arm_of({{1.0, kPi / 2, 0.0, 1.5}});
  EXPECT_THROW(oracle.evaluate(spindle, CapModel::flat), InputError);
  EXPECT_NO_THROW(oracle.evaluate(spindle, CapModel::round));
}

TEST(Oracle, FlatSeparationNeverBelowRound) {
  // S^F ⊂ S^R, so on the same configuration the flat clearance c_F is never below the round one c_R
  // (the separations max(0, c) alike). From brackets [lo, hi] ∋ c the one valid consequence is
  // f.hi ≥ r.lo, which says little while brackets are wide, so both are tightened first (tight()
  // without the early stop at a collision, so penetrations are bracketed too): then f.hi ≥ r.lo says
  // the flat value is not below the round one by more than the brackets' widths (≤ 1e-9).
  OracleOptions o = tight();
  o.stop_at_collision = false;
  o.tolerance_abs = 2e-10;  // × L ≈ 2: widths ≤ 1e-9 (1e-12 runs a piercing tip to the sample budget)
  const double width = 1e-9;
  int above = 0, equal = 0, only_round_collides = 0, both_collide = 0;
  auto compare = [&](const TriangleMesh& mesh, const Arm& arm, const std::string& what) -> double {
    const Oracle oracle(mesh, true);
    const OracleResult f = oracle.evaluate(arm, CapModel::flat, o), r = oracle.evaluate(arm, CapModel::round, o);
    std::printf("%-14s flat %-7s c in [%+.12f, %+.12f] | round %-7s c in [%+.12f, %+.12f]\n", what.c_str(),
                to_string(f.verdict), f.clearance_lo, f.clearance_hi, to_string(r.verdict), r.clearance_lo,
                r.clearance_hi);
    EXPECT_NE(f.verdict, Verdict::unresolved) << what;
    EXPECT_NE(r.verdict, Verdict::unresolved) << what;
    EXPECT_FALSE(f.contained || r.contained) << what;
    EXPECT_LE(f.clearance_hi - f.clearance_lo, width) << what;
    EXPECT_LE(r.clearance_hi - r.clearance_lo, width) << what;
    EXPECT_GE(f.clearance_hi, r.clearance_lo) << what;  // c_F ≥ c_R, up to the widths
    EXPECT_GE(f.hi, r.lo) << what;                      // the separations alike
    if (r.verdict == Verdict::free) {
      EXPECT_EQ(f.verdict, Verdict::free) << what;
    }
    if (f.verdict == Verdict::collide) {
      EXPECT_EQ(r.verdict, Verdict::collide) << what;
    }
    only_round_collides += f.verdict == Verdict::free && r.verdict == Verdict::collide;
    both_collide += f.verdict == Verdict::collide && r.verdict == Verdict::collide;
    if (f.clearance_lo > r.clearance_hi + width) ++above;  // certainly c_F > c_R: a cap decides
    else if (std::abs(f.clearance_lo - r.clearance_lo) <= width) ++equal;  // the lateral surface decides
    return (f.clearance_lo + f.clearance_hi - r.clearance_lo - r.clearance_hi) / 2;
  };
  // A sphere the arms stay clear of (nearest at a tip on 4 of the 12 arms, at the side on 8), and
  // spheres on the tip's tangent, g beyond the tip: the round cap reaches w = 0.04 farther, so
  // c_R ≈ c_F − w while g > 0, and round alone collides for 0 < g < w; at g < 0 the backbone pierces
  // the surface and both clearances are −w.
  const TriangleMesh sphere = make_sphere(Vec3(0.1, 0.05, 0.9), 0.15, 24, 12);
  for (int k = 0; k < 12; ++k) {
    const Arm arm = arm_of({{1.0 + 0.3 * k, 0.4, 0.5 * k, 0.05}, {-2.0, 0.3 + 0.02 * k, 1.0, 0.04}});
    compare(sphere, arm, "far " + std::to_string(k));
    const Frame tip = forward_kinematics(arm).tip.back();
    for (double g : {-0.01, 0.02, 0.07}) {
      const TriangleMesh ahead = make_sphere(tip.translation() + (0.1 + g) * tip.linear().col(2), 0.1, 24, 12);
      const double diff = compare(ahead, arm, "tip " + std::to_string(k) + " g " + std::to_string(g).substr(0, 5));
      EXPECT_NEAR(diff, g > 0 ? 0.04 : 0.0, 1e-3) << k << " " << g;  // facets move it by < 1e-3
    }
  }
  std::printf("c_F > c_R certified on %d, equal on %d; only round collides on %d, both on %d (of 48)\n", above,
              equal, only_round_collides, both_collide);
  // Measured (deterministic): every regime is exercised, caps deciding (separation and verdict) and
  // the lateral surface deciding, free and colliding.
  EXPECT_EQ(above, 4 + 12 + 12);
  EXPECT_EQ(equal, 8 + 12);
  EXPECT_EQ(only_round_collides, 12);
  EXPECT_EQ(both_collide, 12);
}

}  // namespace
}  // namespace cdecom
