#pragma once
// Small geometric helpers shared by the core, oracle and query tests: the §6 default arm, triangle
// soups, random unit vectors and rigid frames (seeded).
#include <array>
#include <cmath>
#include <initializer_list>
#include <random>

#include "cdecom/arm.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom::test {

inline const double kPi = std::acos(-1.0);

inline Arm arm_of(std::initializer_list<Section> secs, const Frame& base = Frame::Identity()) {
  Arm a;
  a.sections = secs;
  a.base = base;
  return a;
}

// §6 default: κ = 1, s = π/2, w = 0.1, φ = 0, base = world.
inline Arm default_arm() { return arm_of({{1.0, kPi / 2, 0.0, 0.1}}); }

// Unconnected triangles, one vertex triple each.
inline TriangleMesh soup(std::initializer_list<std::array<Vec3, 3>> tris) {
  TriangleMesh m;
  for (const auto& t : tris) {
    const int b = static_cast<int>(m.vertices.size());
    for (const Vec3& v : t) m.vertices.push_back(v);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Vec3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}

// A uniformly random rotation and a translation uniform in [−spread, spread]³.
inline Frame random_frame(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  Frame F = Frame::Identity();
  F.linear() = q.toRotationMatrix();
  F.translation() = Vec3(u(rng), u(rng), u(rng));
  return F;
}

}  // namespace cdecom::test
