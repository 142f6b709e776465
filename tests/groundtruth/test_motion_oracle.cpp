// The motion ground truth (motion_oracle.h) on hand-made motions with known answers, and the exact
// certified test (core) checked against it on random motions near a closed sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cdecom/groundtruth/motion_oracle.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/mesh/topology.h"
#include "cdecom/motion/certified_motion.h"
#include "test_geometry.h"

namespace {

using namespace cdecom;
using test::kPi;

// A bent section's tip (κ = −1, s = 1, w = 0.05) sweeps φ past a plate 1 mm thick (see
// tests/core/test_motion.cpp, TipCrossingAThinPlate): colliding for some φ < π/2, free on [π, 3π/2].
TEST(MotionOracle, ThinPlateCrossingAndAFreeSweep) {
  const TriangleMesh plate = make_box(Vec3(0.3, 0.2, 0.5), Vec3(0.301, 0.6, 1.0));
  const Oracle oracle(plate, true);
  const Arm a = test::arm_of({{-1.0, 1.0, 0.0, 0.05}});
  const Arm b = test::arm_of({{-1.0, 1.0, kPi, 0.05}});
  const Arm c = test::arm_of({{-1.0, 1.0, 1.5 * kPi, 0.05}});
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const MotionOracleResult hit = evaluate_motion(oracle, a, b, caps);
    EXPECT_EQ(hit.verdict, Verdict::collide);
    // For φ ∈ [π/2, π] the arm stays at x ≤ w < 0.3, and at φ = 0 it is clear: contact is in (0, 1/2).
    EXPECT_GT(hit.witness_tau, 0.0);
    EXPECT_LT(hit.witness_tau, 0.5);
    const MotionOracleResult free = evaluate_motion(oracle, b, c, caps);
    EXPECT_EQ(free.verdict, Verdict::free);
    EXPECT_GT(free.clearance_lo, 0);
    EXPECT_LE(free.clearance_lo, free.least_hi);
  }
}

// Certified exact against the motion ground truth: a certified collision is never called free, a
// certified free motion is never called colliding unless its clearance is within ε of 0.
TEST(MotionOracle, CertifiedExactAgreesOnRandomMotions) {
  const TriangleMesh sphere = make_sphere_with_triangles(Vec3(0.15, 0, 0.55), 0.08, 300);
  const Oracle oracle(sphere, analyze_topology(sphere).closed());
  const ExactObject exact = prepare_object(sphere);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int decided = 0, collide = 0;
  MotionOracleOptions opt;
  opt.h = 1.0 / 16;
  for (int m = 0; m < 16; ++m) {
    Arm q0, q1;
    for (int i = 0; i < 2; ++i) {
      Section x, y;
      x.w = y.w = 0.04;
      x.s = 0.25 + 0.15 * u(rng);
      y.s = 0.25 + 0.15 * u(rng);
      x.kappa = (2 * u(rng) - 1) * 8;
      y.kappa = (2 * u(rng) - 1) * 8;
      x.phi = (2 * u(rng) - 1) * kPi;
      y.phi = x.phi + (2 * u(rng) - 1) * 0.6;
      q0.sections.push_back(x);
      q1.sections.push_back(y);
    }
    const CapModel caps = m % 2 ? CapModel::round : CapModel::flat;
    const MotionOracleResult truth = evaluate_motion(oracle, q0, q1, caps, opt);
    const MotionCheckResult r = check_motion(q0, q1, caps, exact);
    if (truth.verdict == Verdict::collide) {
      EXPECT_TRUE(r.collision) << "missed, motion " << m;
    }
    if (truth.verdict == Verdict::free) {
      EXPECT_FALSE(r.collision) << "false alarm, motion " << m;
    }
    if (truth.verdict != Verdict::unresolved) ++decided;
    if (truth.verdict == Verdict::collide) ++collide;
  }
  EXPECT_GE(decided, 12);
  EXPECT_GE(collide, 3);
  EXPECT_LE(collide, decided - 3);
}

}  // namespace
