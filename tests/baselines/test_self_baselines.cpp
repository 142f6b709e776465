// The baselines' self-collision (Method::self_collide/self_distance, issue 11) against the exact
// self query and analytic gaps: straight and gently bent arms are free in every method (the joint
// exclusion works), a U-turn's parallel sections at a known gap, a tight U-turn collides, the
// capsule chain never reports more than the exact distance plus its sagitta (so it misses no
// overlap deeper than that), and methods without a self version say so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "baseline_scenes.h"
#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/query/self_collision.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

const double kPi = std::acos(-1.0);
const double kGjk = 3e-6;  // libccd's GJK stops once a step gains < 1e-6 m
const char* kSelfMethods[] = {"exact", "fcl-capsules:16", "fcl-octree:20:16", "fcl-mesh:2000", "fcl-mesh:2000:refit"};

struct SelfAnswer {
  bool collision;
  double distance;
};

SelfAnswer self_of(Method& m, const Arm& arm) {
  m.set_configuration(arm);
  const auto hit = m.self_collide();
  const auto d = m.self_distance();
  EXPECT_TRUE(hit && d) << m.name();
  return {hit.value_or(false), d.value_or(-1)};
}

// Section 1 straight up, section 2 a U-turn of radius R (bend exactly π), section 3 straight back
// down, parallel to section 1 at backbone distance 2R.
Arm u_turn(double R, double w1, double w2, double w3) {
  Arm a;
  a.sections = {{0.0, 0.3, 0.0, w1}, {1 / R, kPi * R, 0.0, w2}, {0.0, 0.2, 0.0, w3}};
  return a;
}

// Strong curls of octarm()'s sections (|κ|w up to 0.95, bends up to 1.9π), so that many self-collide.
Arm curled_arm(std::mt19937_64& g) {
  Arm arm = octarm();
  for (Section& s : arm.sections) {
    s.kappa = (2 * uniform(g) - 1) * 0.95 / s.w;
    s.s = std::min(0.2 + 0.15 * uniform(g), 1.9 * kPi / std::max(std::abs(s.kappa), 1e-9));
    s.phi = (2 * uniform(g) - 1) * kPi;
  }
  return arm;
}

TEST(SelfBaselines, StraightAndGentlyBentArmsAreFree) {
  Arm straight = octarm(), gentle = octarm();
  for (Section& s : straight.sections) s.kappa = 0;
  for (Section& s : gentle.sections) s.kappa *= 0.3;
  for (CapModel caps : {CapModel::flat, CapModel::round})
    for (const char* spec : kSelfMethods) {
      auto m = make_method(spec, caps);
      for (const Arm& arm : {straight, gentle}) {
        const SelfAnswer a = self_of(*m, arm);
        EXPECT_FALSE(a.collision) << spec << " " << to_string(caps);
        // Flat caps: only sections 1 and 3 count, 0.3 m apart. Round caps: an adjacent pair's
        // points just beyond e = 2(w_i + w_j) of the joint count, about w_i + w_j away.
        EXPECT_GT(a.distance, caps == CapModel::flat ? 0.1 : 0.02) << spec << " " << to_string(caps);
      }
    }
}

TEST(SelfBaselines, UTurnAtKnownGapAndTightUTurn) {
  // Flat caps exempt both adjacent pairs (bends ≤ π): the distance is sections 1 and 3's gap.
  const double gap = 2 * 0.06 - 0.02 - 0.01;
  const Arm arm = u_turn(0.06, 0.02, 0.015, 0.01);
  const double exact = self_distance(arm, CapModel::flat).distance;
  ASSERT_NEAR(exact, gap, 1e-14);
  auto capsules = make_method("fcl-capsules:16", CapModel::flat);
  EXPECT_NEAR(self_of(*capsules, arm).distance, gap, kGjk);  // straight sections: exact capsules
  // The tessellation is vertex-inscribed: thinner by w(1 − cos(π/m)) on each side, never thicker
  // on straight sections.
  auto mesh = make_method("fcl-mesh:2000", CapModel::flat);
  const int m = tessellation_layout(arm, CapModel::flat, 2000).segments;
  const double d_mesh = self_of(*mesh, arm).distance;
  EXPECT_GE(d_mesh, gap - 1e-12);
  EXPECT_LE(d_mesh, gap + (0.02 + 0.01) * (1 - std::cos(kPi / m)) + 1e-12);
  // 2R = 0.028 < w1 + w3 = 0.03: overlap by 2 mm, every method and both cap models.
  const Arm tight = u_turn(0.014, 0.02, 0.01, 0.01);
  for (CapModel caps : {CapModel::flat, CapModel::round})
    for (const char* spec : kSelfMethods) {
      auto method = make_method(spec, caps);
      const SelfAnswer a = self_of(*method, tight);
      EXPECT_TRUE(a.collision) << spec << " " << to_string(caps);
      EXPECT_EQ(a.distance, 0) << spec << " " << to_string(caps);
    }
}

// Every arc point lies within the sagitta h of its capsule's chord, so the chain covers every pair
// the rule counts: its distance is at most the exact one (round-capped pieces: clearance) + 2h.
// A chain that skipped a counted pair, or exempted too much around a joint, fails here.
TEST(SelfBaselines, CapsuleChainNeverExceedsExactPlusSagitta) {
  std::mt19937_64 g(11);
  int colliding = 0;
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    auto chain = make_method("fcl-capsules:16", caps);
    for (int n = 0; n < 400; ++n) {
      const Arm arm = curled_arm(g);
      double h = 0;
      for (const Section& s : arm.sections)
        if (s.kappa != 0) h = std::max(h, 2 * std::pow(std::sin(std::abs(s.kappa) * s.s / 16 / 4), 2) / std::abs(s.kappa));
      const SelfDistance e = self_distance(arm, caps);
      const SelfAnswer a = self_of(*chain, arm);
      EXPECT_LE(a.distance, std::max(0.0, e.clearance) + 2 * h + kGjk) << "config " << n << " " << to_string(caps);
      if (e.clearance < -(2 * h + kGjk)) {
        EXPECT_TRUE(a.collision) << "config " << n << " " << to_string(caps);
      }
      colliding += e.collision;
    }
  }
  EXPECT_GT(colliding, 100);  // the set exercises collisions, not only free arms
}

TEST(SelfBaselines, MeshAgreesWithExactAwayFromContact) {
  // Outside a band of the tessellation's error the verdicts agree (both directions).
  std::mt19937_64 g(12);
  int compared = 0;
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    auto mesh = make_method("fcl-mesh:2000", caps);
    for (int n = 0; n < 150; ++n) {
      const Arm arm = curled_arm(g);
      const SelfDistance e = self_distance(arm, caps);
      if (!e.exact || std::abs(e.clearance) < 0.01) continue;
      ++compared;
      mesh->set_configuration(arm);
      EXPECT_EQ(mesh->self_collide(), e.collision) << "config " << n << " " << to_string(caps);
    }
  }
  EXPECT_GT(compared, 150);
}

TEST(SelfBaselines, MethodsWithoutASelfVersionSaySo) {
  for (const char* spec : {"paper", "bullet-gimpact:2000", "ode-opcode:2000", "cgal-points:2000"}) {
    auto m = make_method(spec, CapModel::flat);
    m->set_configuration(octarm());
    EXPECT_FALSE(m->self_collide().has_value()) << spec;
    EXPECT_FALSE(m->self_distance().has_value()) << spec;
  }
}

TEST(SelfBaselines, TessellationSpansFollowTheRings) {
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const Arm arm = octarm();
    const TessellationLayout layout = tessellation_layout(arm, caps, 500);
    const TriangleMesh mesh = tessellate_arm(arm, layout);
    const std::vector<TriangleSpan> spans = tessellation_spans(layout);
    ASSERT_EQ(spans.size(), mesh.triangles.size());
    for (std::size_t t = 0; t < spans.size(); ++t) {
      const TriangleSpan& s = spans[t];
      ASSERT_GE(s.section, 0);
      ASSERT_LT(s.section, 3);
      EXPECT_LE(0, s.lo);
      EXPECT_LE(s.lo, s.hi);
      EXPECT_LE(s.hi, 1);
      // Each vertex lies within w (plus a ring spacing along) of its section's backbone span.
      const Section& sec = arm.sections[s.section];
      const double ds = sec.s / layout.rings[s.section];
      for (int v : mesh.triangles[t]) {
        double best = 1e9;
        for (double f = s.lo; f <= s.hi + 1e-12; f += std::max(1e-3, (s.hi - s.lo) / 8))
          best = std::min(best, (mesh.vertices[v] - backbone_frame(arm, s.section, f * sec.s).translation()).norm());
        EXPECT_LE(best, sec.w + ds + 1e-9) << "triangle " << t;
      }
    }
  }
}

}  // namespace
