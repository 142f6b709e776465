#pragma once
// Shared scenes for the baseline tests: a fixed OctArm-like arm, clear cases (far apart, deep
// overlap) and seeded near-contact cases (a sphere placed against the tube within a few mm),
// with the exact method's answer as the truth.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/methods/method.h"

namespace cdecom::test {

inline Arm octarm() {
  Arm a;
  a.sections = {{3.0, 0.35, 0.3, 0.045}, {-5.0, 0.3, 1.2, 0.035}, {8.0, 0.25, -2.0, 0.025}};
  return a;
}

// Frame on the backbone of section i at arc length sigma (x, y span the normal disc).
inline Frame backbone_frame(const Arm& arm, int i, double sigma) {
  return forward_kinematics(arm).start[i] * arc_transform(arm.sections[i].kappa, sigma);
}

// Far from the arm (nothing within a metre).
inline TriangleMesh far_object() { return make_sphere_with_triangles(Vec3(2, 2, 2), 0.1, 2000); }

// A box the first section passes straight through: its surface crosses the tube.
inline TriangleMesh crossing_box(const Arm& arm) {
  const Vec3 c = backbone_frame(arm, 0, 0.5 * arm.sections[0].s).translation();
  return make_box(c - Vec3(0.06, 0.06, 0.06), c + Vec3(0.06, 0.06, 0.06));
}

struct Case {
  Arm arm;
  TriangleMesh object;
};

// Uniform in [0, 1) from 53 bits: the same on every standard library.
inline double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// `count` near-contact cases: a random configuration, a sphere of radius 0.05 whose centre is
// w + 0.05 + δ from a random backbone point along a random normal, δ uniform in [−band, band].
inline std::vector<Case> near_contact_cases(int count, double band, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  const double pi = std::acos(-1.0);
  std::vector<Case> cases;
  for (int c = 0; c < count; ++c) {
    Arm arm = octarm();
    for (Section& s : arm.sections) {
      s.kappa = (2 * uniform(g) - 1) * 6;
      s.s = 0.2 + 0.15 * uniform(g);
      s.phi = (2 * uniform(g) - 1) * pi;
    }
    const int i = static_cast<int>(uniform(g) * 3);
    const Frame F = backbone_frame(arm, i, (0.2 + 0.6 * uniform(g)) * arm.sections[i].s);
    const double a = 2 * pi * uniform(g), delta = (2 * uniform(g) - 1) * band;
    const Vec3 n = std::cos(a) * F.linear().col(0) + std::sin(a) * F.linear().col(1);
    const Vec3 centre = F.translation() + (arm.sections[i].w + 0.05 + delta) * n;
    cases.push_back({arm, make_sphere_with_triangles(centre, 0.05, 2000)});
  }
  return cases;
}

// How many cases `method` answers differently from `truth` (both prepared per case).
inline int disagreements(Method& method, Method& truth, const std::vector<Case>& cases, int* truth_hits = nullptr) {
  int diff = 0, hits = 0;
  for (const Case& c : cases) {
    method.prepare(c.object);
    method.set_configuration(c.arm);
    truth.prepare(c.object);
    truth.set_configuration(c.arm);
    const bool t = truth.collide();
    hits += t;
    diff += method.collide() != t;
  }
  if (truth_hits) *truth_hits = hits;
  return diff;
}

}  // namespace cdecom::test
