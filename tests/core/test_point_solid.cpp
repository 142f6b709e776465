// Point membership and point-to-solid distance for both cap models (design note §2), against
// analytic values of §6, identities (I1) and (I2) on random points (U25), and an independent
// disc-sampling oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cdecom/distance/point_solid.h"
#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

namespace {

const double r2 = std::sqrt(0.5);
const Vec3 kA(r2 - 1, 0, r2), kU(r2, 0, r2), kV(-r2, 0, r2), kY(0, 1, 0);

double signed_flat(const Vec3& p, const Arm& arm) {
  return signed_distance_point_arm(p, make_subarcs(arm, forward_kinematics(arm)), CapModel::flat).signed_distance;
}
double signed_round(const Vec3& p, const Arm& arm) {
  return signed_distance_point_arm(p, make_subarcs(arm, forward_kinematics(arm)), CapModel::round).signed_distance;
}

// Dense samples of one section's backbone, tangents and discs (independent of the sub-arcs).
struct SampledSection {
  std::vector<Vec3> P, T;
  double h = 0, kappa = 0, w = 0;
  SampledSection(const Frame& F, const Section& sec, int n) : h(sec.s / n), kappa(sec.kappa), w(sec.w) {
    for (int k = 0; k <= n; ++k) {
      P.push_back(backbone_point(F, sec.kappa, k * h));
      T.push_back(backbone_tangent(F, sec.kappa, k * h));
    }
  }
  // Backbone distance from samples: d ≤ result ≤ d + h/2 (1-Lipschitz, §5).
  double backbone(const Vec3& p) const {
    double d = INFINITY;
    for (const Vec3& q : P) d = std::min(d, (p - q).norm());
    return d;
  }
  // Distance to the union of sampled discs: Hausdorff error ≤ (1 + |κ|w) h/2 (§5).
  double discs(const Vec3& p) const {
    double d = INFINITY;
    for (std::size_t k = 0; k < P.size(); ++k) d = std::min(d, distance_point_disc(p, {P[k], T[k], w}));
    return d;
  }
  // Flat membership from the definition: some normal disc contains p. Roots of
  // f(σ) = (p − P(σ))·T(σ) by sign changes of the samples, then bisection on the exact curve.
  bool in_flat(const Vec3& p, const Frame& F) const {
    auto f = [&](double s) { return (p - backbone_point(F, kappa, s)).dot(backbone_tangent(F, kappa, s)); };
    for (std::size_t k = 0; k + 1 < P.size(); ++k) {
      double a = k * h, b = (k + 1) * h, fa = (p - P[k]).dot(T[k]), fb = (p - P[k + 1]).dot(T[k + 1]);
      if (fa == 0 && (p - P[k]).norm() <= w) return true;
      if ((fa < 0) == (fb < 0)) continue;
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (a + b), fm = f(m);
        if ((fm < 0) == (fa < 0)) a = m, fa = fm;
        else b = m;
      }
      if ((p - backbone_point(F, kappa, 0.5 * (a + b))).norm() <= w) return true;
    }
    return (p - P.back()).dot(T.back()) == 0 && (p - P.back()).norm() <= w;
  }
};

}  // namespace

TEST(PointSolid, DefaultSetupAnalyticValues) {
  const Arm arm = default_arm();
  // Radially outside the arc interior: both models give |offset| − w.
  EXPECT_NEAR(signed_flat(kA + 0.3 * kU, arm), 0.2, 1e-15);
  EXPECT_NEAR(signed_round(kA + 0.3 * kU, arm), 0.2, 1e-15);
  EXPECT_NEAR(signed_round(kA + 0.25 * kY, arm), 0.15, 1e-15);
  // Inside near a: depth w − d_Γ in both models (the end discs are far).
  EXPECT_NEAR(signed_flat(kA + 0.03 * kU, arm), -0.07, 1e-15);
  EXPECT_NEAR(signed_round(kA - 0.03 * kU, arm), -0.07, 1e-15);
  // Below the base disc (z < 0): flat sees the disc, round the hemisphere.
  EXPECT_NEAR(signed_flat(Vec3(0, 0, -0.05), arm), 0.05, 1e-15);
  EXPECT_NEAR(signed_round(Vec3(0, 0, -0.05), arm), -0.05, 1e-15);
  EXPECT_NEAR(signed_flat(Vec3(0.05, 0.02, -0.05), arm), 0.05, 1e-15);
  EXPECT_NEAR(signed_flat(Vec3(0.2, 0, -0.05), arm), std::hypot(0.05, 0.1), 1e-15);
  EXPECT_NEAR(signed_round(Vec3(0.2, 0, -0.05), arm), std::hypot(0.05, 0.2) - 0.1, 1e-15);
  // Beyond the tip disc (plane x = −1, tip (−1, 0, 1)).
  EXPECT_NEAR(signed_flat(Vec3(-1.04, 0.05, 1.03), arm), 0.04, 1e-15);
  EXPECT_NEAR(signed_round(Vec3(-1.04, 0, 1), arm), -0.06, 1e-15);
  // Flat inside, next to the base disc: the exact depth is the distance to that disc.
  EXPECT_NEAR(signed_flat(Vec3(0.05, 0, 0.01), arm), -0.01, 1e-12);
  // Membership agrees with the signs.
  EXPECT_TRUE(point_in_arm(kA + 0.099 * kU, arm, CapModel::flat));
  EXPECT_FALSE(point_in_arm(kA + 0.101 * kU, arm, CapModel::flat));
  EXPECT_FALSE(point_in_arm(Vec3(0, 0, -0.05), arm, CapModel::flat));
  EXPECT_TRUE(point_in_arm(Vec3(0, 0, -0.05), arm, CapModel::round));
  EXPECT_EQ(distance_point_arm(kA, arm, CapModel::flat), 0.0);
  EXPECT_NEAR(distance_point_arm(Vec3(0, 0, -0.05), arm, CapModel::flat), 0.05, 1e-15);
}

TEST(PointSolid, U21SpindleRoundCollidesFlatIsInputError) {
  // w = 1.5 > r = 1; the point at polar (0.3, 225°) about the centre (−1, 0, 0).
  const Arm arm = arm_of({{1.0, kPi / 2, 0.0, 1.5}});
  const Vec3 p = Vec3(-1, 0, 0) + 0.3 * Vec3(std::cos(1.25 * kPi), 0, std::sin(1.25 * kPi));
  const double d_gamma = signed_round(p, arm) + 1.5;
  EXPECT_NEAR(d_gamma, 1.2305544, 1e-7);
  EXPECT_TRUE(point_in_arm(p, arm, CapModel::round));
  EXPECT_EQ(distance_point_arm(p, arm, CapModel::round), 0.0);
  EXPECT_THROW(point_in_arm(p, arm, CapModel::flat), InputError);
  EXPECT_THROW(distance_point_arm(p, arm, CapModel::flat), InputError);
}

TEST(PointSolid, U22RadiusStepAtJoint) {
  // Straight w = .2 on z ∈ [0,1], then w = .1 on z ∈ [1,2].
  const Arm arm = arm_of({{0, 1, 0, 0.2}, {0, 1, 0, 0.1}});
  const Vec3 p(0.12, 0, 1.05);
  EXPECT_FALSE(point_in_arm(p, arm, CapModel::flat));
  EXPECT_NEAR(distance_point_arm(p, arm, CapModel::flat), 0.02, 1e-15);  // wall of section 2
  EXPECT_TRUE(point_in_arm(p, arm, CapModel::round));                      // ball of section 1
  const Vec3 q(0.15, 0, 1.08);
  EXPECT_NEAR(distance_point_arm(q, arm, CapModel::flat), 0.05, 1e-15);  // wall 2 vs disc 1: 0.05, 0.08
  // The annulus 0.1 < ρ < 0.2 at z = 1 belongs to the larger cap only.
  EXPECT_TRUE(point_in_arm(Vec3(0.15, 0, 1.0), arm, CapModel::flat));
  EXPECT_FALSE(point_in_arm(Vec3(0.15, 0, 1.0 + 1e-9), arm, CapModel::flat));
}

TEST(PointSolid, RandomPointsAgainstSamplingOracleAndIdentities) {
  // U25: (I1) through flat membership against the disc definition, (I2) for round membership,
  // and both distances against dense sampling with its certified error bounds.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const int n_sections = cases(10000) / 100, n_points = 100;
  int flat_in = 0, flat_out = 0, checked = 0;
  for (int c = 0; c < n_sections; ++c) {
    Arm arm = random_arm(rng, 1);
    const Section& sec = arm.sections[0];
    const Frame F = forward_kinematics(arm).start[0];
    const SampledSection S(F, sec, 2000);
    const std::vector<SubArc> arcs = make_subarcs(arm, forward_kinematics(arm));
    const int m = static_cast<int>(arcs.size());
    const double band_flat = (1 + std::abs(sec.kappa) * sec.w) * S.h / 2 + 1e-14;
    for (int k = 0; k < n_points; ++k) {
      const Vec3 p = S.P[static_cast<std::size_t>(u(rng) * 2000)] + sec.w * 2.5 * u(rng) * random_unit(rng);
      const double sf = signed_distance_point_section(p, arcs.data(), m, CapModel::flat);
      const double sr = signed_distance_point_section(p, arcs.data(), m, CapModel::round);
      const bool inf_ = point_in_section(p, arcs.data(), m, CapModel::flat);
      const bool inr = point_in_section(p, arcs.data(), m, CapModel::round);
      EXPECT_EQ(inf_, sf <= 0);
      EXPECT_EQ(inr, sr <= 0);
      // Round: d_Γ − w against the sampled backbone distance.
      const double dg = S.backbone(p);
      EXPECT_LE(sr + sec.w, dg + 1e-14);
      EXPECT_GE(sr + sec.w, dg - S.h / 2 - 1e-14);
      // (I2): S^R = S^F ∪ B(P(0), w) ∪ B(P(s), w), away from the boundaries.
      if (std::abs(sr) > 1e-9 && std::abs(sf) > 1e-9) {
        const bool balls = (p - S.P.front()).norm() <= sec.w || (p - S.P.back()).norm() <= sec.w;
        EXPECT_EQ(inr, inf_ || balls) << "I2 at case " << c;
      }
      // (I1): flat membership against the definition (union of normal discs).
      if (std::abs(sf) > 1e-6) {
        EXPECT_EQ(inf_, S.in_flat(p, F)) << "I1 at case " << c << " sf=" << sf;
        ++checked;
      }
      // Flat distance outside against the sampled discs.
      if (sf > 0) {
        const double dd = S.discs(p);
        EXPECT_LE(sf, dd + 1e-14);
        EXPECT_GE(sf, dd - band_flat);
        ++flat_out;
      } else {
        ++flat_in;
      }
    }
  }
  // The generator must produce both kinds of points for the test to mean anything.
  EXPECT_GT(flat_in, n_sections * n_points / 10);
  EXPECT_GT(flat_out, n_sections * n_points / 10);
  EXPECT_GT(checked, n_sections * n_points * 9 / 10);
}

TEST(PointSolid, SplittingASectionKeepsPointDistances) {
  // U5 at the point level: (κ, s) against (κ, s/2) twice; the joint disc is interior.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < cases(10000); ++c) {
    Arm one = random_arm(rng, 1);
    Arm two = one;
    Section h = one.sections[0];
    h.s /= 2;
    two.sections = {h, h};
    two.sections[1].phi = 0;
    const Vec3 p = random_backbone_point(rng, one) + 2.5 * one.sections[0].w * u(rng) * random_unit(rng);
    for (CapModel caps : {CapModel::flat, CapModel::round}) {
      const auto a1 = make_subarcs(one, forward_kinematics(one)), a2 = make_subarcs(two, forward_kinematics(two));
      const double d1 = signed_distance_point_arm(p, a1, caps).signed_distance;
      const double d2 = signed_distance_point_arm(p, a2, caps).signed_distance;
      if (d1 > 0 || d2 > 0) {
        EXPECT_NEAR(d1, d2, 1e-13) << c;
      }
      if (std::abs(d1) > 1e-12) {
        EXPECT_EQ(point_in_arm(p, a1, caps), point_in_arm(p, a2, caps)) << c;
      }
    }
  }
}
