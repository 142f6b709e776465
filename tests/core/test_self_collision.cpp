// Self-collision between sections (motion-and-planning.md §4, the rule in self_collision.h):
// analytic arms with known gaps (parallel straight sections after a U-turn, a third section folded
// back onto the first), the rule's edge cases (bend exactly π and beyond, equal radii, straight
// followed by bent), and consistency of collide/distance/batch over random default-like arms.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "cdecom/error.h"
#include "cdecom/query/self_collision.h"
#include "test_geometry.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Section 1 straight up (L1), section 2 a U-turn of radius R2 (bend exactly π), section 3 straight
// back down: parallel to section 1 at backbone distance 2·R2.
Arm u_turn(double R2, double w1, double w2, double w3, const Section& third) {
  Section s3 = third;
  s3.w = w3;
  return arm_of({{0.0, 0.3, 0.0, w1}, {1 / R2, kPi * R2, 0.0, w2}, s3});
}

TEST(SelfCollision, ParallelStraightSectionsAtKnownGap) {
  for (CapModel caps : {CapModel::round, CapModel::flat}) {
    const Arm arm = u_turn(0.06, 0.02, 0.015, 0.01, {0.0, 0.2, 0.0, 0});
    const SelfDistance d = self_distance_pair(prepare_arm(arm, caps), 0, 2);
    EXPECT_FALSE(d.collision);
    EXPECT_NEAR(d.distance, 2 * 0.06 - 0.02 - 0.01, 1e-14) << to_string(caps);
    EXPECT_EQ(d.section_a, 0);
    EXPECT_EQ(d.section_b, 2);
    EXPECT_TRUE(d.exact);  // side by side: exact for flat caps too
    EXPECT_NEAR((d.on_a - d.on_b).norm(), d.distance, 1e-14);
    // The whole arm: flat caps exempt the adjacent pairs (bends ≤ π); round caps count the U's
    // points beyond e = 2(w2 + w3) before its end against section 3's start, chord 2R·sin(e/2R).
    const SelfDistance all = self_distance(arm, caps);
    if (caps == CapModel::flat) {
      EXPECT_EQ(all.distance, d.distance);
    } else {
      EXPECT_NEAR(all.distance, 0.12 * std::sin(0.05 / 0.12) - 0.025, 1e-13);
      EXPECT_EQ(all.section_a, 1);
    }
    EXPECT_FALSE(self_collide(arm, caps));
    // A tighter U-turn: 2·R2 = 0.028 < w1 + w3 = 0.03, they overlap by 0.002.
    const Arm tight = u_turn(0.014, 0.02, 0.01, 0.01, {0.0, 0.2, 0.0, 0});
    const SelfDistance t = self_distance(tight, caps);
    EXPECT_TRUE(t.collision);
    EXPECT_TRUE(t.exact);
    EXPECT_EQ(t.distance, 0);
    EXPECT_TRUE(self_collide(tight, caps));
    // Exactly touching counts: 2·R2 = w1 + w3.
    const Arm touch = u_turn(0.015, 0.02, 0.01, 0.01, {0.0, 0.2, 0.0, 0});
    EXPECT_TRUE(self_collide(touch, caps)) << to_string(caps);
  }
}

TEST(SelfCollision, ThirdSectionFoldedBackOntoTheFirst) {
  // After the U-turn, section 3 bends by π/2 toward section 1 (R3 = 0.05): its tip at x-distance
  // 2·R2 − R3 = 0.07 from section 1's axis, heading straight at it.
  const Arm arm = u_turn(0.06, 0.02, 0.015, 0.01, {20.0, 0.05 * kPi / 2, 0.0, 0});
  const SelfDistance r = self_distance_pair(prepare_arm(arm, CapModel::round), 0, 2);
  EXPECT_NEAR(r.distance, 0.07 - 0.02 - 0.01, 1e-13);  // tip hemisphere to section 1's side
  EXPECT_EQ(r.section_a, 0);
  EXPECT_EQ(r.section_b, 2);
  EXPECT_TRUE(r.exact);
  // Flat caps: the tip's cap disc faces section 1, true gap 0.07 − 0.02 = 0.05; the flat query
  // reports the round lower bound and says it is not exact.
  const SelfDistance f = self_distance_pair(prepare_arm(arm, CapModel::flat), 0, 2);
  EXPECT_FALSE(f.exact);
  EXPECT_LE(f.distance, 0.05);
  EXPECT_NEAR(f.distance, 0.04, 1e-13);
  // A narrower U (R2 = 0.04) puts the tip at 2·0.04 − 0.05 = 0.03 = w1 + w3: touching counts.
  const Arm touch = u_turn(0.04, 0.02, 0.015, 0.01, {20.0, 0.05 * kPi / 2, 0.0, 0});
  EXPECT_TRUE(self_collide(touch, CapModel::round));
}

TEST(SelfCollision, AdjacentBendExactlyPi) {
  // Two sections: straight, then a U-turn of radius R bent by exactly π.
  const double R = 0.06, w1 = 0.02, w2 = 0.015, W = w1 + w2;
  const Arm arm = arm_of({{0.0, 0.3, 0.0, w1}, {1 / R, kPi * R, 0.0, w2}});
  // Flat caps: both bends ≤ π, the sections lie on either side of the joint plane: exempt.
  const SelfDistance f = self_distance(arm, CapModel::flat);
  EXPECT_FALSE(f.collision);
  EXPECT_EQ(f.distance, kInf);
  // Round caps: the least counted pair is the joint point against the U's point at arc length
  // e = 2W, chord 2R·sin(W/R).
  const SelfDistance r = self_distance(arm, CapModel::round);
  EXPECT_FALSE(r.collision);
  EXPECT_NEAR(r.distance, 2 * R * std::sin(W / R) - W, 1e-13);
  // A U-turn so tight that the tip disc overlaps section 1's end disc in the joint plane
  // (2R = 0.05 < w1 + w2 = 0.065): still exempt at exactly π (the stated rule) ...
  const Arm tight = arm_of({{0.0, 0.3, 0.0, 0.045}, {1 / 0.025, kPi * 0.025, 0.0, 0.02}});
  EXPECT_FALSE(self_collide(tight, CapModel::flat));
  // ... and a collision once the bend passes π and the tip dips below the joint plane.
  const Arm past = arm_of({{0.0, 0.3, 0.0, 0.045}, {1 / 0.025, 1.1 * kPi * 0.025, 0.0, 0.02}});
  EXPECT_TRUE(self_collide(past, CapModel::flat));
  // Bent past π far from section 1 (wide U, 2R ≫ w1 + w2): no collision.
  const Arm wide = arm_of({{0.0, 0.3, 0.0, 0.02}, {1 / 0.06, 1.2 * kPi * 0.06, 0.0, 0.015}});
  EXPECT_FALSE(self_collide(wide, CapModel::flat));
  EXPECT_FALSE(self_collide(wide, CapModel::round));
  // Folded all the way (bend 1.9π): section 2 curls back into section 1.
  const Arm curl = arm_of({{0.0, 0.3, 0.0, 0.02}, {1 / 0.06, 1.9 * kPi * 0.06, 0.0, 0.015}});
  EXPECT_TRUE(self_collide(curl, CapModel::flat));
  EXPECT_TRUE(self_collide(curl, CapModel::round));
}

TEST(SelfCollision, EqualRadiiStraightSections) {
  // Straight after straight with equal radii: flat caps exempt; round caps count pairs with one
  // point beyond e = 2(w1 + w2) of the joint: least distance e − W = W.
  const double w = 0.03;
  const Arm arm = arm_of({{0.0, 0.3, 0.0, w}, {0.0, 0.25, 0.7, w}});
  EXPECT_EQ(self_distance(arm, CapModel::flat).distance, kInf);
  const SelfDistance r = self_distance(arm, CapModel::round);
  EXPECT_NEAR(r.distance, 2 * w, 1e-15);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(joint_exclusion_length(w, w), 4 * w);
}

TEST(SelfCollision, StraightFollowedByBentNeverCollides) {
  // Section 2 in the forward half-space of the joint (bend ≤ π), section 1 behind it: for any
  // curvature, no counted pair comes within W (round) and the flat pair is exempt.
  for (double k : {1.0, 10.0, 30.0, 49.0})
    for (double bend : {0.5, kPi / 2, 2.0, kPi}) {
      const Arm arm = arm_of({{0.0, 0.3, 0.0, 0.02}, {k, bend / k, 0.3, 0.02}});
      EXPECT_FALSE(self_collide(arm, CapModel::round)) << k << " " << bend;
      EXPECT_FALSE(self_collide(arm, CapModel::flat)) << k << " " << bend;
    }
}

TEST(SelfCollision, OneSectionHasNoPairs) {
  const SelfDistance d = self_distance(default_arm(), CapModel::round);
  EXPECT_FALSE(d.collision);
  EXPECT_EQ(d.distance, kInf);
  EXPECT_EQ(d.section_a, -1);
}

Arm random_octarm(std::mt19937_64& rng) {
  const double w[3] = {0.045, 0.035, 0.025}, lmin[3] = {0.25, 0.2, 0.15}, lmax[3] = {0.4, 0.35, 0.3},
               kmax[3] = {8, 10, 12};
  Arm arm;
  for (int i = 0; i < 3; ++i) {
    std::uniform_real_distribution<double> k(-kmax[i], kmax[i]), s(lmin[i], lmax[i]), p(-kPi, kPi);
    arm.sections.push_back({k(rng), s(rng), p(rng), w[i]});
  }
  return arm;
}

TEST(SelfCollision, CollideDistanceAndBatchAgree) {
  std::mt19937_64 rng(11);
  std::vector<Arm> arms;
  for (int i = 0; i < 2000; ++i) arms.push_back(random_octarm(rng));
  for (CapModel caps : {CapModel::round, CapModel::flat}) {
    const auto hits = self_collide_batch(arms, caps, 2);
    const auto dists = self_distance_batch(arms, caps, 2);
    int n_hit = 0;
    for (std::size_t k = 0; k < arms.size(); ++k) {
      const SelfDistance one = self_distance(arms[k], caps);
      ASSERT_EQ(bool(hits[k]), one.collision) << k;
      ASSERT_EQ(dists[k].collision, one.collision);
      ASSERT_EQ(dists[k].distance, one.distance);
      if (!one.collision && one.section_a >= 0) {
        EXPECT_NEAR((one.on_a - one.on_b).norm(), one.distance, 1e-12);
      }
      n_hit += one.collision;
    }
    // Round caps contain flat caps: every flat collision is a round one.
    if (caps == CapModel::flat)
      for (std::size_t k = 0; k < arms.size(); ++k) {
        if (dists[k].collision) {
          EXPECT_TRUE(self_collide(arms[k], CapModel::round)) << k;
        }
      }
    EXPECT_GT(n_hit, 0);                                     // the default ranges do self-collide
    EXPECT_LT(n_hit, static_cast<int>(arms.size()));
  }
}

TEST(SelfCollision, BadInputThrows) {
  Arm bad = arm_of({{0.0, 0.3, 0.0, 0.02}, {60.0, 0.05, 0.0, 0.02}});  // |κ|w = 1.2
  EXPECT_THROW(self_distance(bad, CapModel::flat), InputError);
  EXPECT_THROW(self_collide_batch({bad}, CapModel::flat), InputError);
}

}  // namespace
