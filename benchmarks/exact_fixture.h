#pragma once
// The fixed inputs of the exact core's benchmarks (bench_exact, core_counts): per scene the prepared
// object and 2,000 seeded random configurations (seed 2012), prepared with flat and round caps; and
// the kernel's 4,096 seeded (sub-arc, triangle) pairs near the arc. One definition, so the timings
// and the callgrind instruction counts measure the same queries.
#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cdecom/io/random_configurations.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/io/scene.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/query/arm_mesh.h"
#include "harness.h"

namespace cdecom::bench {

struct ExactFixture {
  Scene scene;
  ExactObject object;
  std::vector<Arm> arms;
  std::vector<PreparedArm> prepared[2];  // flat, round
  double colliding_fraction = 0;
};

// An S-section arm for the sections scaling: the OctArm's total length (about 0.6–1.05 m) split
// into S sections tapering from 4.5 to 2.5 cm radius, curvature up to 8/m (the OctArm first
// section's), so the whole arm bends alike for every S.
inline ArmDescription sections_arm(int s) {
  ArmDescription d;
  d.name = "sections-" + std::to_string(s);
  for (int i = 0; i < s; ++i) {
    SectionShape sh;
    sh.radius = s == 1 ? 0.045 : 0.045 - 0.02 * i / (s - 1);
    sh.length_min = 0.6 / s;
    sh.length_max = 1.05 / s;
    sh.curvature_max = std::min(8.0, 0.9 / sh.radius);
    d.sections.push_back(sh);
  }
  return d;
}

// "teapot", "bunny", "sphere" (datasets/scenes); "bunny-69k": the 69,666-triangle bunny posed onto
// the bunny scene, with the bunny scene's arm and configurations; "sphere-N": the sphere scene's
// sphere (centre (0, 0, 0.41), radius 0.18) with N triangles; "sections-S": the sphere scene with
// S-section arms (sections_arm). The last two are the scaling runs (scripts/make_core_scaling.py).
inline const ExactFixture& exact_fixture(const std::string& name) {
  static std::map<std::string, ExactFixture> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  ExactFixture f;
  if (name == "bunny-69k") {
    f.scene = harness::scene("bunny");
    f.object = prepare_object(harness::bunny69k_like_scene());
  } else if (name.rfind("sphere-", 0) == 0) {
    f.scene = harness::scene("sphere");
    f.object = prepare_object(make_sphere_with_triangles(Vec3(0, 0, 0.41), 0.18, std::stoi(name.substr(7))));
  } else if (name.rfind("sections-", 0) == 0) {
    f.scene = harness::scene("sphere");
    f.scene.arm = sections_arm(std::stoi(name.substr(9)));
    f.object = prepare_object(f.scene.object);
  } else {
    f.scene = harness::scene(name);
    f.object = prepare_object(f.scene.object);
  }
  f.arms = random_configurations(f.scene.arm, 2000, 2012);
  for (int c = 0; c < 2; ++c)
    for (const Arm& a : f.arms) f.prepared[c].push_back(prepare_arm(a, c == 0 ? CapModel::flat : CapModel::round));
  int hits = 0;
  for (const PreparedArm& a : f.prepared[0]) hits += collide(a, f.object);
  f.colliding_fraction = static_cast<double>(hits) / static_cast<double>(f.arms.size());
  return cache.emplace(name, std::move(f)).first->second;
}

struct KernelPairs {
  std::vector<SubArc> arcs;
  std::vector<std::array<Vec3, 3>> triangles;
};

// Random (sub-arc, triangle) pairs near the arc, like the pairs the BVH lets through (seed 5).
inline const KernelPairs& kernel_pairs() {
  static const KernelPairs pairs = [] {
    KernelPairs p;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 4096; ++i) {
      Arm arm;
      arm.sections = {{8 * u(rng), 0.3, 3 * u(rng), 0.04}};
      std::vector<SubArc> a = make_subarcs(arm, forward_kinematics(arm));
      p.arcs.push_back(a[0]);
      const Vec3 c = a[0].point(0.5 + 0.5 * u(rng)) + 0.08 * Vec3(u(rng), u(rng), u(rng));
      p.triangles.push_back({c + 0.05 * Vec3(u(rng), u(rng), u(rng)), c + 0.05 * Vec3(u(rng), u(rng), u(rng)),
                             c + 0.05 * Vec3(u(rng), u(rng), u(rng))});
    }
    return p;
  }();
  return pairs;
}

}  // namespace cdecom::bench
