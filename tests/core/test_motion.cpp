// The motion bound (motion-and-planning.md §2) against sampled displacements of material points,
// and the certified test (§3) on hand-made motions with known answers and against dense sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/motion/certified_motion.h"
#include "cdecom/motion/motion_bound.h"
#include "cdecom/query/arm_mesh.h"
#include "test_geometry.h"

namespace {

using namespace cdecom;
using test::kPi;

// A material point (section i, arc fraction u, offset v in the frame at σ = u·s): |v| ≤ w covers
// the flat-cap discs (v ⟂ z) and every ball of the round-cap tube (§2).
struct MaterialPoint {
  std::size_t i;
  double u;
  Vec3 v;
};

Vec3 position(const Arm& arm, const MaterialPoint& p) {
  const ArmFrames f = forward_kinematics(arm);
  const Section& s = arm.sections[p.i];
  return f.start[p.i] * arc_transform(s.kappa, p.u * s.s) * p.v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Random ends: 1–3 sections, s ∈ [0.1, 0.6], |κ| ≤ 12 (bends to 7.2 rad, past 2π), φ over two turns;
// a third of the motions send κ through 0 (opposite signs at the ends), a third are short.
void random_motion(std::mt19937_64& rng, Arm& q0, Arm& q1) {
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 1 + static_cast<int>(u(rng) * 3) % 3;
  q0 = Arm{};
  q0.base = test::random_frame(rng, 0.5);
  q1 = q0;
  const double kind = u(rng);
  for (int i = 0; i < n; ++i) {
    Section a, b;
    a.w = b.w = 0.02 + 0.08 * u(rng);
    a.s = 0.1 + 0.5 * u(rng);
    a.kappa = (2 * u(rng) - 1) * 12;
    a.phi = (2 * u(rng) - 1) * 2 * kPi;
    if (kind < 1.0 / 3) {  // short: up to 20 % of the ranges
      b.s = std::clamp(a.s + (2 * u(rng) - 1) * 0.1, 0.1, 0.6);
      b.kappa = std::clamp(a.kappa + (2 * u(rng) - 1) * 4.8, -12.0, 12.0);
      b.phi = a.phi + (2 * u(rng) - 1) * 0.4 * kPi;
    } else {
      b.s = 0.1 + 0.5 * u(rng);
      b.kappa = (2 * u(rng) - 1) * 12;
      if (kind < 2.0 / 3) b.kappa = -std::copysign(std::abs(b.kappa), a.kappa);  // through κ = 0
      b.phi = (2 * u(rng) - 1) * 2 * kPi;
    }
    q0.sections.push_back(a);
    q1.sections.push_back(b);
  }
}

MaterialPoint random_point(std::mt19937_64& rng, const Arm& q) {
  std::uniform_real_distribution<double> u(0, 1);
  MaterialPoint p;
  p.i = static_cast<std::size_t>(u(rng) * q.sections.size()) % q.sections.size();
  const double r = u(rng);
  p.u = r < 0.2 ? 1.0 : (r < 0.3 ? 0.0 : u(rng));  // tips and bases often
  const double w = q.sections[p.i].w;
  const Vec3 dir = test::random_unit(rng);
  p.v = (u(rng) < 0.5 ? w : w * u(rng)) * dir;  // the surface often
  const Vec3 rim(dir.x(), dir.y(), 0);
  if (u(rng) < 0.5 && rim.norm() > 1e-6) p.v = rim.normalized() * w;  // flat-cap disc rim
  return p;
}

TEST(MotionBound, NeverExceededBySampledDisplacements) {
  std::mt19937_64 rng(20261215);
  const int motions = 10000, points = 6, steps = 32;
  std::vector<double> ratio_all, ratio_tip;
  double worst = 0;
  Arm q0, q1, q;
  for (int m = 0; m < motions; ++m) {
    random_motion(rng, q0, q1);
    const double M = motion_bound(q0, q1);
    ASSERT_GT(M, 0);
    double motion_max = 0;
    for (int k = 0; k < points + 1; ++k) {
      MaterialPoint p = random_point(rng, q0);
      if (k == points) p = {q0.sections.size() - 1, 1.0, Vec3::Zero()};  // the tip
      interpolate(q0, q1, 0.0, q);
      Vec3 prev = position(q, p);
      double speed = 0;
      for (int j = 1; j <= steps; ++j) {
        interpolate(q0, q1, double(j) / steps, q);
        const Vec3 x = position(q, p);
        speed = std::max(speed, (x - prev).norm() * steps);  // chord ≤ arc ≤ M·Δτ
        prev = x;
      }
      ASSERT_LE(speed, M * (1 + 1e-9)) << "motion " << m << " point " << k;
      motion_max = std::max(motion_max, speed / M);
      if (k == points) ratio_tip.push_back(speed / M);
      else ratio_all.push_back(speed / M);
    }
    worst = std::max(worst, motion_max);
  }
  const auto [mn, mx] = std::minmax_element(ratio_all.begin(), ratio_all.end());
  std::cout << "observed speed / M over " << motions << " motions: points median " << median(ratio_all) << " min "
            << *mn << " max " << *mx << "; tip median " << median(ratio_tip) << " min "
            << *std::min_element(ratio_tip.begin(), ratio_tip.end()) << " max "
            << *std::max_element(ratio_tip.begin(), ratio_tip.end()) << "\n";
  // Tightness: a bound 10× too large would be useless for the certified test.
  EXPECT_GT(worst, 0.1);
}

// Analytic cases: a straight section that only lengthens moves its tip by exactly |Δs| (M = |Δs|);
// a section that only turns φ moves its tip round the z axis.
TEST(MotionBound, AnalyticStraightSlideIsTight) {
  const Arm q0 = test::arm_of({{0.0, 0.5, 0.0, 0.1}});
  const Arm q1 = test::arm_of({{0.0, 1.25, 0.0, 0.1}});
  EXPECT_DOUBLE_EQ(motion_bound(q0, q1), 0.75);
  const Arm r0 = test::arm_of({{2.0, 1.0, 0.0, 0.1}});
  const Arm r1 = test::arm_of({{2.0, 1.0, 0.5, 0.1}});
  // B(φ) = R_1 = s + w; the tip's own distance to the axis is |X| = (1 − cos 2)/2 < s + w.
  EXPECT_DOUBLE_EQ(motion_bound(r0, r1), 0.5 * 1.1);
}

TEST(MotionBound, InterpolationKeepsTheEndsAndDoesNotWrapPhi) {
  const Arm q0 = test::arm_of({{-3.0, 0.4, 3.0, 0.05}, {0.1, 0.3, 0.0, 0.04}});
  const Arm q1 = test::arm_of({{3.0, 0.2, -3.0, 0.05}, {0.3, 0.5, 7.0, 0.04}});
  const Arm e = interpolate(q0, q1, 1.0);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(e.sections[i].kappa, q1.sections[i].kappa);
    EXPECT_EQ(e.sections[i].phi, q1.sections[i].phi);
  }
  EXPECT_DOUBLE_EQ(interpolate(q0, q1, 0.5).sections[0].phi, 0.0);  // 3 → −3 passes 0, not π
  EXPECT_DOUBLE_EQ(interpolate(q0, q1, 0.5).sections[0].kappa, 0.0);
}

TEST(MotionBound, BadMotionsAreInputErrors) {
  const Arm a = test::arm_of({{1.0, 0.5, 0.0, 0.1}});
  const Arm two = test::arm_of({{1.0, 0.5, 0.0, 0.1}, {1.0, 0.5, 0.0, 0.1}});
  const Arm fat = test::arm_of({{1.0, 0.5, 0.0, 0.2}});
  const Arm bent = test::arm_of({{12.0, 0.5, 0.0, 0.1}});  // |κ|w = 1.2
  Arm moved = a;
  moved.base.translation().x() = 1;
  Arm nan = a;
  nan.sections[0].s = std::nan("");
  EXPECT_THROW(validate_motion(a, two, CapModel::flat), InputError);
  EXPECT_THROW(validate_motion(a, fat, CapModel::flat), InputError);
  EXPECT_THROW(validate_motion(a, moved, CapModel::flat), InputError);
  EXPECT_THROW(validate_motion(a, nan, CapModel::round), InputError);
  EXPECT_THROW(validate_motion(a, bent, CapModel::flat), InputError);
  EXPECT_NO_THROW(validate_motion(a, bent, CapModel::round));  // round caps stay well defined
  const ExactObject obj = prepare_object(make_box(Vec3(5, 5, 5), Vec3(6, 6, 6)));
  EXPECT_THROW(check_motion(a, bent, CapModel::flat, obj), InputError);
}

double clearance_at(const Arm& q0, const Arm& q1, double tau, CapModel caps, const ExactObject& obj) {
  return distance(interpolate(q0, q1, tau), caps, obj).distance;
}

bool collides_at(const Arm& q0, const Arm& q1, double tau, CapModel caps, const ExactObject& obj) {
  return distance(interpolate(q0, q1, tau), caps, obj).collision;
}

void expect_valid_witness(const MotionCheckResult& r, const Arm& q0, const Arm& q1, CapModel caps,
                          const ExactObject& obj) {
  ASSERT_TRUE(r.collision);
  EXPECT_FALSE(r.exhausted);
  ASSERT_GE(r.witness_tau, 0.0);
  ASSERT_LE(r.witness_tau, 1.0);
  EXPECT_TRUE(collides_at(q0, q1, r.witness_tau, caps, obj)) << "witness τ " << r.witness_tau;
}

// A straight section (w = 0.1, s = 1) swings through κ = 0 from −0.3 to 0.3: its backbone passes
// a small triangle at (0, 0, 0.95) at τ = 1/2, while at the ends the tube is ≥ 0.035 away.
TEST(CertifiedMotion, SectionSwingingThroughATriangle) {
  const Arm q0 = test::arm_of({{-0.3, 1.0, 0.0, 0.1}});
  const Arm q1 = test::arm_of({{0.3, 1.0, 0.0, 0.1}});
  const ExactObject hit =
      prepare_object(test::soup({{Vec3(-0.005, 0, 0.95), Vec3(0.005, 0, 0.95), Vec3(0, 0.005, 0.955)}}));
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    ASSERT_FALSE(collides_at(q0, q1, 0.0, caps, hit));
    ASSERT_FALSE(collides_at(q0, q1, 1.0, caps, hit));
    const MotionCheckResult r = check_motion(q0, q1, caps, hit);
    expect_valid_witness(r, q0, q1, caps, hit);
    EXPECT_GE(r.queries, 3u);
  }
  // The same triangle moved to the plane y = 0.25: the backbone stays in y = 0, so the clearance
  // is ≥ 0.25 − w everywhere and equals 0.15 at τ = 1/2.
  const ExactObject off =
      prepare_object(test::soup({{Vec3(-0.005, 0.25, 0.95), Vec3(0.005, 0.25, 0.95), Vec3(0, 0.25, 0.96)}}));
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const MotionCheckResult r = check_motion(q0, q1, caps, off);
    EXPECT_FALSE(r.collision);
    EXPECT_EQ(r.witness_tau, -1);
    EXPECT_GT(r.clearance_bound, 0);
    EXPECT_LE(r.clearance_bound, 0.15 + 1e-12);
  }
}

// A straight section lengthening from 0.5 to 1.5 beside a triangle in the plane x = 0.15: clearance
// 0.05 once the tube is level with it (the disc rim at s = 0.5 is 0.112 away), so free with a bound
// ≤ 0.05; in the plane x = 0.09 the tube cuts it.
TEST(CertifiedMotion, StraightSectionSlidingPastATriangle) {
  const Arm q0 = test::arm_of({{0.0, 0.5, 0.0, 0.1}});
  const Arm q1 = test::arm_of({{0.0, 1.5, 0.0, 0.1}});
  auto tri = [](double x) {
    return prepare_object(test::soup({{Vec3(x, -0.1, 0.6), Vec3(x, 0.1, 0.6), Vec3(x, 0, 0.8)}}));
  };
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const MotionCheckResult free = check_motion(q0, q1, caps, tri(0.15));
    EXPECT_FALSE(free.collision);
    EXPECT_GT(free.clearance_bound, 0);
    EXPECT_LE(free.clearance_bound, 0.05 + 1e-12);
    EXPECT_NEAR(clearance_at(q0, q1, 0.5, caps, tri(0.15)), 0.05, 1e-12);
    const MotionCheckResult hit = check_motion(q0, q1, caps, tri(0.09));
    expect_valid_witness(hit, q0, q1, caps, tri(0.09));
  }
}

// The tip of a bent section (κ = −1, s = 1: tip at radius (1 − cos 1) ≈ 0.4597 from the z axis,
// height sin 1) sweeps φ from 0 to π past a plate 1 mm thick (x ∈ [0.3, 0.301]). The backbone tip
// is inside the plate at φ = acos(0.3005/0.4597) ≈ 49°; at φ = 0, π/2 and π the arm is clear, so
// three evenly spaced states miss it.
TEST(CertifiedMotion, TipCrossingAThinPlate) {
  const Arm q0 = test::arm_of({{-1.0, 1.0, 0.0, 0.05}});
  const Arm q1 = test::arm_of({{-1.0, 1.0, kPi, 0.05}});
  const ExactObject plate = prepare_object(make_box(Vec3(0.3, 0.2, 0.5), Vec3(0.301, 0.6, 1.0)));
  const double tip_r = 1 - std::cos(1.0);
  const double tau_star = std::acos(0.3005 / tip_r) / kPi;
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    ASSERT_TRUE(collides_at(q0, q1, tau_star, caps, plate));
    for (double t : {0.0, 0.5, 1.0}) ASSERT_FALSE(collides_at(q0, q1, t, caps, plate)) << t;
    const MotionCheckResult r = check_motion(q0, q1, caps, plate);
    expect_valid_witness(r, q0, q1, caps, plate);
  }
}

// Property test against brute force: random motions near a closed sphere, each also sampled at
// 801 evenly spaced states. A sampled collision must be found; a free verdict's bound must lie
// below every sampled clearance; every witness must collide.
TEST(CertifiedMotion, AgreesWithDenseSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const ExactObject sphere = prepare_object(make_sphere_with_triangles(Vec3(0.15, 0, 0.55), 0.08, 500));
  int collisions = 0, frees = 0;
  for (int m = 0; m < 80; ++m) {
    Arm q0, q1;
    for (int i = 0; i < 2; ++i) {
      Section a, b;
      a.w = b.w = 0.04;
      a.s = 0.25 + 0.15 * u(rng);
      b.s = 0.25 + 0.15 * u(rng);
      a.kappa = (2 * u(rng) - 1) * 8;
      b.kappa = (2 * u(rng) - 1) * 8;
      a.phi = (2 * u(rng) - 1) * kPi;
      b.phi = a.phi + (2 * u(rng) - 1) * 1.0;
      q0.sections.push_back(a);
      q1.sections.push_back(b);
    }
    const CapModel caps = m % 2 ? CapModel::round : CapModel::flat;
    const MotionCheckResult r = check_motion(q0, q1, caps, sphere);
    ASSERT_FALSE(r.exhausted);
    bool sampled_hit = false;
    double sampled_min = 1e300;
    for (int k = 0; k <= 800 && !sampled_hit; ++k) {
      const ArmMeshDistance d = distance(interpolate(q0, q1, k / 800.0), caps, sphere);
      sampled_hit = d.collision;
      sampled_min = std::min(sampled_min, d.distance);
    }
    if (sampled_hit) {
      EXPECT_TRUE(r.collision) << "missed collision, motion " << m;
    }
    if (r.collision) {
      ++collisions;
      expect_valid_witness(r, q0, q1, caps, sphere);
    } else {
      ++frees;
      EXPECT_LE(r.clearance_bound, sampled_min) << "motion " << m;
    }
  }
  EXPECT_GT(collisions, 10);
  EXPECT_GT(frees, 10);
}

TEST(CertifiedMotion, EmptyObjectIsFreeWithInfiniteClearance) {
  const ExactObject none = prepare_object(TriangleMesh{});
  const MotionCheckResult r =
      check_motion(test::default_arm(), test::arm_of({{-1.0, 1.0, 2.0, 0.1}}), CapModel::flat, none);
  EXPECT_FALSE(r.collision);
  EXPECT_TRUE(std::isinf(r.clearance_bound));
}

}  // namespace
