// The self-collision oracle (groundtruth/self_oracle.h) against analytic gaps, and the exact self
// query (core query/self_collision.h) against the oracle on random and near-contact
// configurations of the default arm, both cap models: no misclassification, and the kernel's
// clearance inside the certified bracket (flat caps: the kernel's value is a certified lower bound,
// inside the bracket when it says it is exact).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cdecom/groundtruth/self_oracle.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/query/self_collision.h"

using namespace cdecom;

namespace {

const double kPi = std::acos(-1.0);

ArmDescription octarm() {
  ArmDescription d;
  d.name = "octarm-like";
  d.sections = {{0.045, 0.25, 0.40, 8}, {0.035, 0.20, 0.35, 10}, {0.025, 0.15, 0.30, 12}};
  return d;
}

Arm u_turn(double R2, double w2 = 0.015) {
  Arm a;
  a.sections = {{0.0, 0.3, 0.0, 0.02}, {1 / R2, kPi * R2, 0.0, w2}, {0.0, 0.2, 0.0, 0.01}};
  return a;
}

TEST(SelfOracle, AnalyticUTurn) {
  // Flat: adjacent pairs exempt, the parallel gap 2R − w1 − w3. Round: the (2, 3) joint's counted
  // pair at e = 2(w2 + w3), chord 2R·sin(e/2R) − (w2 + w3).
  const SelfOracleResult f = self_oracle(u_turn(0.06), CapModel::flat);
  EXPECT_EQ(f.verdict, Verdict::free);
  EXPECT_LE(f.lo, 0.09);
  EXPECT_GE(f.hi, 0.09);
  EXPECT_LT(f.hi - f.lo, 1e-6);
  const double round_gap = 0.12 * std::sin(0.05 / 0.12) - 0.025;
  const SelfOracleResult r = self_oracle(u_turn(0.06), CapModel::round);
  EXPECT_EQ(r.verdict, Verdict::free);
  EXPECT_LE(r.lo, round_gap);
  EXPECT_GE(r.hi, round_gap);
  EXPECT_LT(r.hi - r.lo, 1e-6);
  EXPECT_EQ(self_oracle(u_turn(0.014, 0.01), CapModel::round).verdict, Verdict::collide);
  EXPECT_EQ(self_oracle(u_turn(0.014, 0.01), CapModel::flat).verdict, Verdict::collide);
}

void expect_agree(const Arm& a, CapModel caps, int& unresolved, const char* what, std::size_t k) {
  const SelfDistance s = self_distance(a, caps);
  const SelfOracleResult o = self_oracle(a, caps);
  // The kernel's (round-capped) clearance lies in the oracle's certified round bracket, always.
  const double tol = 1e-12 + 1e-6 * std::abs(o.round_hi);
  EXPECT_GE(s.clearance, o.lo - tol) << what << " " << k << " " << to_string(caps);
  EXPECT_LE(s.clearance, o.round_hi + tol) << what << " " << k << " " << to_string(caps);
  // Flat caps with the closest pair at a cap (not exact): the oracle cannot certify flat contact
  // either; the kernel's answer is the conservative one, checked only through the bracket above.
  if (caps == CapModel::flat && !s.exact && o.verdict == Verdict::unresolved) return;
  if (o.verdict == Verdict::unresolved) {
    ++unresolved;
    std::printf("unresolved %s %zu %s: kernel %g exact %d, oracle [%g, %g]\n", what, k, to_string(caps), s.clearance,
                s.exact, o.lo, o.hi);
    return;
  }
  if (caps == CapModel::round || s.exact) {
    EXPECT_EQ(s.collision, o.verdict == Verdict::collide) << what << " " << k << " " << to_string(caps);
    if (o.verdict == Verdict::free) {
      EXPECT_GE(s.clearance, o.lo - 1e-12) << what << " " << k;
      EXPECT_LE(s.clearance, o.hi + 1e-12) << what << " " << k;
    }
  } else {
    // Flat, not exact: conservative — never free where the oracle certifies a collision, and the
    // value never above an attained flat distance.
    if (o.verdict == Verdict::collide) {
      EXPECT_TRUE(s.collision) << what << " " << k;
    }
    EXPECT_LE(s.clearance, o.hi + 1e-12) << what << " " << k;
  }
  if (o.verdict == Verdict::free) {
    EXPECT_FALSE(s.collision && s.exact) << what << " " << k;
  }
}

TEST(SelfOracle, KernelAgreesOnRandomConfigurations) {
  const std::vector<Arm> arms = random_configurations(octarm(), 1000, 7);
  for (CapModel caps : {CapModel::round, CapModel::flat}) {
    int unresolved = 0;
    for (std::size_t k = 0; k < arms.size(); ++k) expect_agree(arms[k], caps, unresolved, "random", k);
    EXPECT_LE(unresolved, 2) << to_string(caps);
  }
}

TEST(SelfOracle, KernelAgreesNearContact) {
  for (CapModel caps : {CapModel::round, CapModel::flat})
    for (double band : {1e-3, 1e-6}) {
      const std::vector<Arm> arms = self_near_contact_configurations(octarm(), caps, 60, band, 3);
      EXPECT_GE(arms.size(), 50u) << to_string(caps) << " " << band;
      int unresolved = 0;
      for (std::size_t k = 0; k < arms.size(); ++k) expect_agree(arms[k], caps, unresolved, "near", k);
      EXPECT_LE(unresolved, 2) << to_string(caps) << " " << band;
    }
}

}  // namespace
