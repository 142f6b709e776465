#pragma once
// Shared helpers for the whole-arm query tests: the default setup of design note §6 and random
// arms and triangles placed near the backbone so that about half of the cases collide.
#include <cmath>
#include <random>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/triangle_mesh.h"
#include "test_geometry.h"

namespace cdecom::testing {

using test::arm_of;
using test::default_arm;
using test::kPi;
using test::random_frame;
using test::random_unit;
using test::soup;

// Number of random cases; CDECOM_QUICK_TESTS shrinks it for debugging builds only.
inline int cases(int n) {
#ifdef CDECOM_QUICK_TESTS
  return n / 20;
#else
  return n;
#endif
}

// 1–3 sections with |κ|w ≤ 0.95 (valid for both cap models); κ is sometimes exactly 0 or tiny,
// bends reach ~2π so sections have several sub-arcs.
inline Arm random_arm(std::mt19937_64& rng, int max_sections = 3) {
  std::uniform_real_distribution<double> u(0, 1);
  Arm arm;
  const int n = 1 + static_cast<int>(u(rng) * max_sections) % max_sections;
  for (int i = 0; i < n; ++i) {
    Section s;
    s.w = 0.03 + 0.12 * u(rng);
    s.s = 0.2 + 0.8 * u(rng);
    const double pick = u(rng);
    if (pick < 0.1) s.kappa = 0;
    else if (pick < 0.15) s.kappa = (u(rng) - 0.5) * 1e-10;
    else s.kappa = (2 * u(rng) - 1) * std::min(6.0, 0.95 / s.w);
    s.phi = (2 * u(rng) - 1) * kPi;
    arm.sections.push_back(s);
  }
  arm.base = random_frame(rng, 0.5);
  return arm;
}

// A random backbone point of the arm.
inline Vec3 random_backbone_point(std::mt19937_64& rng, const Arm& arm) {
  std::uniform_real_distribution<double> u(0, 1);
  const ArmFrames f = forward_kinematics(arm);
  const std::size_t i = static_cast<std::size_t>(u(rng) * arm.sections.size()) % arm.sections.size();
  // Ends are picked often so the caps and joints are exercised.
  const double r = u(rng);
  const double sigma = r < 0.15 ? 0.0 : (r < 0.3 ? arm.sections[i].s : u(rng) * arm.sections[i].s);
  return backbone_point(f.start[i], arm.sections[i].kappa, sigma);
}

// `count` random triangles near the backbone: centre within ~0.5 of a backbone point, size up to
// `size`; shapes are kept away from slivers (the oracle's covering radius uses the longest edge).
inline TriangleMesh random_triangles_near(std::mt19937_64& rng, const Arm& arm, int count, double size) {
  std::uniform_real_distribution<double> u(0, 1);
  TriangleMesh m;
  for (int k = 0; k < count; ++k) {
    const Vec3 c = random_backbone_point(rng, arm) + (0.02 + 0.5 * u(rng)) * random_unit(rng);
    const double r = size * (0.2 + 0.8 * u(rng));
    const Vec3 n = random_unit(rng);
    const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    const double a0 = 2 * kPi * u(rng);
    const int b = static_cast<int>(m.vertices.size());
    for (int j = 0; j < 3; ++j) {
      const double a = a0 + j * 2 * kPi / 3 + (u(rng) - 0.5) * 1.2;
      m.vertices.push_back(c + r * (0.6 + 0.4 * u(rng)) * (std::cos(a) * e1 + std::sin(a) * e2));
    }
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

}  // namespace cdecom::testing
