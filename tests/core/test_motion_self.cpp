// The certified motion test with self-collision (motion-and-planning.md §3–4): the clearance is
// min(d_env, d_self/2) because the motion bound covers every arm point, so a gap between two
// sections shrinks at most twice as fast. A sweep through a self-collision must be caught even
// when both ends are free, in empty space.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cdecom/motion/certified_motion.h"
#include "cdecom/motion/motion_bound.h"
#include "cdecom/query/self_collision.h"
#include "test_geometry.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

// Straight, a U-turn of radius 0.06, then a quarter bend of radius 0.05 whose direction φ3 sweeps:
// at φ3 = 0 the tip points at section 1 (gap 0.07 − 0.045 − 0.03 < 0), at ±π/2 it points sideways.
Arm folded(double phi3) {
  return arm_of({{0.0, 0.3, 0.0, 0.045}, {1 / 0.06, kPi * 0.06, 0.0, 0.03}, {20.0, 0.05 * kPi / 2, phi3, 0.03}});
}

TEST(MotionSelf, SweepThroughASelfCollisionIsCaught) {
  const ExactObject empty = prepare_object(TriangleMesh{});
  for (CapModel caps : {CapModel::round, CapModel::flat}) {
    ASSERT_FALSE(self_collide(folded(kPi / 2), caps));
    ASSERT_FALSE(self_collide(folded(-kPi / 2), caps));
    ASSERT_TRUE(self_collide(folded(0.0), caps));
    MotionCheckOptions opt;
    EXPECT_FALSE(check_motion(folded(kPi / 2), folded(-kPi / 2), caps, empty, opt).collision);
    opt.self_collision = true;
    const MotionCheckResult r = check_motion(folded(kPi / 2), folded(-kPi / 2), caps, empty, opt);
    EXPECT_TRUE(r.collision) << to_string(caps);
    EXPECT_TRUE(r.self);
    EXPECT_FALSE(r.exhausted);
    Arm q;
    interpolate(folded(kPi / 2), folded(-kPi / 2), r.witness_tau, q);
    EXPECT_TRUE(self_collide(q, caps)) << r.witness_tau;
  }
}

TEST(MotionSelf, FreeMotionHasACertifiedBound) {
  // φ3 from π/2 to 2π/3 stays sideways-away: free, and the bound is at most half the least self gap
  // seen at the ends (d = min(d_env, d_self/2) with d_env = +inf here).
  const ExactObject empty = prepare_object(TriangleMesh{});
  MotionCheckOptions opt;
  opt.self_collision = true;
  const MotionCheckResult r = check_motion(folded(kPi / 2), folded(2 * kPi / 3), CapModel::round, empty, opt);
  ASSERT_FALSE(r.collision);
  const double d0 = self_distance(folded(kPi / 2), CapModel::round).distance;
  const double d1 = self_distance(folded(2 * kPi / 3), CapModel::round).distance;
  EXPECT_GT(r.clearance_bound, 0);
  EXPECT_LE(r.clearance_bound, 0.5 * std::min(d0, d1));
  // Dense check along the motion: the self gap never drops below twice the bound.
  for (int k = 0; k <= 200; ++k) {
    Arm q;
    interpolate(folded(kPi / 2), folded(2 * kPi / 3), k / 200.0, q);
    EXPECT_GE(self_distance(q, CapModel::round).distance, 2 * r.clearance_bound - 1e-12) << k;
  }
}

TEST(MotionSelf, ShortMotionBoundIsHalfTheSelfGapMinusTheMotionBound) {
  // A motion so short that [0, 1] is accepted at once: with d = d_self/2 at both ends (no object),
  // the bound is (d(0) + d(1) − M)/2, M = motion_bound(q0, q1) (up to its 1e-9 relative slack).
  const ExactObject empty = prepare_object(TriangleMesh{});
  MotionCheckOptions opt;
  opt.self_collision = true;
  const Arm q0 = folded(kPi / 2), q1 = folded(kPi / 2 + 1e-4);
  const MotionCheckResult r = check_motion(q0, q1, CapModel::round, empty, opt);
  ASSERT_FALSE(r.collision);
  EXPECT_EQ(r.queries, 2u);
  const double s0 = self_distance(q0, CapModel::round).distance, s1 = self_distance(q1, CapModel::round).distance;
  const double M = motion_bound(q0, q1);
  EXPECT_NEAR(r.clearance_bound, 0.5 * (0.5 * s0 + 0.5 * s1 - M), 1e-9 * M + 1e-15);
}

}  // namespace
