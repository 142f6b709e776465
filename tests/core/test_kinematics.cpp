// Forward kinematics (design note §1) and sub-arcs: analytic values, the κ → 0 limit, U4.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/QR>

#include "cdecom/kinematics/forward.h"
#include "cdecom/kinematics/stable_functions.h"
#include "cdecom/kinematics/subarc.h"

using namespace cdecom;

namespace {
const double kPi = std::acos(-1.0);

Arm arm_of(std::initializer_list<Section> secs) {
  Arm a;
  a.sections = secs;
  return a;
}
}  // namespace

TEST(StableFunctions, MatchClosedFormsAndLimits) {
  for (double t : {1e-3, 0.1, 0.7, 1.2}) {
    EXPECT_NEAR(sinc(t), std::sin(t) / t, 1e-16);
    EXPECT_NEAR(tanc(t), std::tan(t) / t, 1e-15);
    EXPECT_NEAR(atanc(t), std::atan(t) / t, 1e-16);
  }
  EXPECT_EQ(sinc(0.0), 1.0);
  EXPECT_EQ(tanc(0.0), 1.0);
  EXPECT_EQ(atanc(0.0), 1.0);
  // Just below the series switch at 1e-4 the series agrees with the closed forms to rounding.
  for (double t : {0.99999e-4, -0.5e-4, 1e-6}) {
    EXPECT_NEAR(sinc(t), std::sin(t) / t, 2.3e-16);
    EXPECT_NEAR(tanc(t), std::tan(t) / t, 2.3e-16);
    EXPECT_NEAR(atanc(t), std::atan(t) / t, 2.3e-16);
  }
}

TEST(ForwardKinematics, QuarterCircle) {
  const ArmFrames f = forward_kinematics(arm_of({{1.0, kPi / 2, 0.0, 0.1}}));
  EXPECT_NEAR((f.tip[0].translation() - Vec3(-1, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((f.tip[0].linear().col(2) - Vec3(-1, 0, 0)).norm(), 0, 1e-15);
  // Centre of curvature at o − x/κ = (−1, 0, 0): every backbone point is at distance 1 from it.
  for (double sigma = 0; sigma <= kPi / 2; sigma += 0.1)
    EXPECT_NEAR((backbone_point(f.start[0], 1.0, sigma) - Vec3(-1, 0, 0)).norm(), 1.0, 1e-15);
}

TEST(ForwardKinematics, U4_SCurveAndTwist) {
  ArmFrames f = forward_kinematics(arm_of({{1, kPi / 2, 0, .1}, {-1, kPi / 2, 0, .1}}));
  EXPECT_NEAR((f.tip[1].translation() - Vec3(-2, 0, 2)).norm(), 0, 1e-14);
  EXPECT_NEAR((f.tip[1].linear().col(2) - Vec3(0, 0, 1)).norm(), 0, 1e-14);
  f = forward_kinematics(arm_of({{1, kPi / 2, 0, .1}, {1, kPi / 2, kPi / 2, .1}}));
  EXPECT_NEAR((f.tip[1].translation() - Vec3(-2, -1, 1)).norm(), 0, 1e-14);
  EXPECT_NEAR((f.tip[1].linear().col(2) - Vec3(0, -1, 0)).norm(), 0, 1e-14);
}

TEST(ForwardKinematics, TinyCurvatureHasNoCancellation) {
  // U3's premise: at κ = 1e-8, s = 1 the tip deflection is −κ s²/2 = −5e-9 (the naive formula gives 0).
  const Vec3 off = arc_offset(1e-8, 1.0);
  EXPECT_NEAR(off.x(), -5e-9, 1e-22);
  EXPECT_NEAR(off.z(), 1.0, 1e-16);
  EXPECT_EQ(arc_offset(0.0, 2.0), Vec3(0, 0, 2));
  // Continuity in κ across 0: |X| ≈ κ s²/2.
  EXPECT_NEAR(arc_offset(1e-12, 1.0).x(), -5e-13, 1e-26);
  EXPECT_NEAR(arc_offset(-1e-12, 1.0).x(), 5e-13, 1e-26);
}

TEST(ForwardKinematics, TipFrameEqualsBackbonePointAndTangent) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> k(-8, 8), s(0.05, 0.6), phi(-kPi, kPi);
  for (int trial = 0; trial < 200; ++trial) {
    Arm arm = arm_of({{k(rng), s(rng), phi(rng), .02}, {k(rng), s(rng), phi(rng), .02}, {k(rng), s(rng), phi(rng), .02}});
    arm.base = Frame(Eigen::AngleAxisd(phi(rng), Vec3(1, 2, 3).normalized()));
    arm.base.translation() = Vec3(0.1, -0.2, 0.3);
    const ArmFrames f = forward_kinematics(arm);
    for (std::size_t i = 0; i < 3; ++i) {
      const Section& sec = arm.sections[i];
      EXPECT_NEAR((backbone_point(f.start[i], sec.kappa, sec.s) - f.tip[i].translation()).norm(), 0, 1e-14);
      EXPECT_NEAR((backbone_tangent(f.start[i], sec.kappa, sec.s) - f.tip[i].linear().col(2)).norm(), 0, 1e-14);
      if (i + 1 < 3) {  // joints are tangent-continuous
        EXPECT_NEAR((f.start[i + 1].translation() - f.tip[i].translation()).norm(), 0, 1e-15);
        EXPECT_NEAR((f.start[i + 1].linear().col(2) - f.tip[i].linear().col(2)).norm(), 0, 1e-14);
      }
    }
  }
}

// §1 "Chain": every start frame is orthonormal to rounding, over a long chain and from a base
// whose rotation is off by a shear and a scale (the frame is then the Q of base·Rz(φ) = QR).
TEST(ForwardKinematics, StartFramesStayOrthonormal) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> k(-8, 8), s(0.05, 0.6), phi(-kPi, kPi);
  Arm chain;
  for (int i = 0; i < 300; ++i) chain.sections.push_back({k(rng), s(rng), phi(rng), .02});
  Arm sloppy = arm_of({{2, 0.3, 0.4, .02}, {-3, 0.2, 1.1, .02}});
  for (double off : {1e-9, 1e-6, 1e-3, 0.2}) {
    sloppy.base.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    sloppy.base.linear() *= (Mat3() << 1 + off, off, 0, 0, 1 - off, off, 0, 0, 1).finished();
    const Mat3 F0 = sloppy.base.linear() * Eigen::AngleAxisd(0.4, Vec3::UnitZ()).toRotationMatrix();
    const ArmFrames f = forward_kinematics(sloppy);
    Eigen::HouseholderQR<Mat3> qr(F0);
    Mat3 Q = qr.householderQ();
    const Mat3 R = qr.matrixQR().triangularView<Eigen::Upper>();
    for (int c = 0; c < 3; ++c)
      if (R(c, c) < 0) Q.col(c) = -Q.col(c);
    EXPECT_NEAR((f.start[0].linear() - Q).cwiseAbs().maxCoeff(), 0, 1e-15) << off;
    for (const Frame& F : f.start)
      EXPECT_NEAR((F.linear().transpose() * F.linear() - Mat3::Identity()).cwiseAbs().maxCoeff(), 0, 1e-15) << off;
  }
  const ArmFrames f = forward_kinematics(chain);
  for (const Frame& F : f.start)
    EXPECT_NEAR((F.linear().transpose() * F.linear() - Mat3::Identity()).cwiseAbs().maxCoeff(), 0, 1e-15);
}

// prepare_arm chains sections through append_subarcs' tips: they must be forward_kinematics'
// frames bit for bit, so that every query sees one arm.
TEST(SubArc, AppendReturnsTheForwardKinematicsTipExactly) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> k(-30, 30), s(0.05, 0.6), phi(-kPi, kPi);
  for (int trial = 0; trial < 300; ++trial) {
    Arm arm = arm_of({{k(rng), s(rng), phi(rng), .02}, {trial % 7 == 0 ? 0.0 : k(rng), s(rng), phi(rng), .02}});
    arm.base = Frame(Eigen::AngleAxisd(phi(rng), Vec3(3, -1, 2).normalized()));
    arm.base.translation() = Vec3(0.5, 0.1, -0.2);
    const ArmFrames f = forward_kinematics(arm);
    Frame tip = arm.base;
    std::vector<SubArc> arcs;
    for (std::size_t i = 0; i < arm.sections.size(); ++i) {
      const Frame start = section_start_frame(tip, arm.sections[i].phi);
      EXPECT_TRUE(start.matrix() == f.start[i].matrix()) << trial;
      tip = append_subarcs(start, arm.sections[i], static_cast<int>(i), arcs);
      EXPECT_TRUE(tip.matrix() == f.tip[i].matrix()) << trial;
      EXPECT_TRUE(arcs.back().B2 == f.tip[i].translation()) << trial;
    }
  }
}

TEST(SubArc, BezierLiesOnTheArcAndSplitsAtMostQuarterTurns) {
  EXPECT_EQ(subarc_count(0.0, 1.0), 1);
  EXPECT_EQ(subarc_count(1.0, kPi / 2), 1);
  EXPECT_EQ(subarc_count(1.0, kPi / 2 + 1e-9), 2);
  EXPECT_EQ(subarc_count(-2.0, 2.5 * kPi), 10);
  for (double kappa : {0.0, 1e-12, -1e-7, 1.0, -3.0, 7.5}) {
    const Arm arm = arm_of({{kappa, 1.3, 0.4, .05}});
    const ArmFrames f = forward_kinematics(arm);
    const std::vector<SubArc> arcs = make_subarcs(arm, f);
    ASSERT_EQ(static_cast<int>(arcs.size()), subarc_count(kappa, 1.3));
    for (const SubArc& a : arcs) {
      EXPECT_LE(std::abs(a.kappa * a.len), kPi / 2 + 1e-15);
      // The rational Bézier is the exact arc: compare with the backbone at the matching arc length.
      for (double lam = 0; lam <= 1.0; lam += 0.125) {
        const Vec3 p = a.point(lam);
        double best = 1e9;
        for (int k = 0; k <= 4000; ++k)
          best = std::min(best, (p - backbone_point(f.start[0], kappa, 1.3 * k / 4000)).norm());
        EXPECT_LT(best, 1.3 / 4000);  // on the arc up to the sampling spacing
        if (std::abs(kappa) > 1e-3) {
          // Exactly on the circle of radius 1/κ around the centre o − x/κ.
          const Vec3 c = f.start[0].translation() - f.start[0].linear().col(0) / kappa;
          EXPECT_NEAR((p - c).norm(), 1 / std::abs(kappa), 1e-13 / std::abs(kappa));
        }
      }
    }
  }
}
