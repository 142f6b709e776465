// distance_from_hint (query/distance_hint.h): seeding the search with any triangle (the previous
// witness along a motion, a random one, none, out of range) must leave the distance and the
// collision verdict exactly those of distance(), for both cap models and both traversals.
#include <gtest/gtest.h>

#include <random>

#include "cdecom/mesh/procedural.h"
#include "cdecom/query/distance_hint.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

TEST(DistanceFromHint, SameDistanceAsUnseededForAnyHint) {
  std::mt19937_64 rng(1720);
  std::uniform_int_distribution<int> pick(0, 1 << 20);
  int hits = 0, total = 0;
  for (int c = 0; c < cases(800); ++c) {
    const Arm arm = random_arm(rng);
    const TriangleMesh mesh = random_triangles_near(rng, arm, 1 + c % 8, 0.12);
    const ExactObject o = prepare_object(mesh);
    const PreparedArm p = prepare_arm(arm, c % 2 ? CapModel::round : CapModel::flat);
    for (const Traversal tr : {Traversal::bvh, Traversal::brute_force}) {
      QueryOptions opt;
      opt.traversal = tr;
      const ArmMeshDistance d = distance(p, o, opt);
      const int n = static_cast<int>(mesh.triangles.size());
      for (const int hint : {d.triangle, pick(rng) % n, (d.triangle + 1) % n, -1, n, -7}) {
        const ArmMeshDistance h = distance_from_hint(p, o, hint, opt);
        EXPECT_EQ(h.distance, d.distance) << "case " << c << " hint " << hint;
        EXPECT_EQ(h.collision, d.collision) << "case " << c << " hint " << hint;
      }
      hits += d.collision;
      ++total;
    }
  }
  EXPECT_GT(hits, total / 10);
  EXPECT_LT(hits, total - total / 20);  // free cases too (where the seed matters most)
}

TEST(DistanceFromHint, AlongAMotionOnAClosedObject) {
  // Consecutive configurations seeded with the previous witness, around and inside a closed sphere.
  std::mt19937_64 rng(1721);
  const ExactObject sphere = prepare_object(make_sphere_with_triangles(Vec3(0.1, 0, 0.3), 0.25, 800));
  Arm a = random_arm(rng), b = random_arm(rng);
  b.sections.resize(a.sections.size(), a.sections.back());
  int hint = -1;
  for (int k = 0; k <= cases(400); ++k) {
    Arm m = a;
    const double u = k / static_cast<double>(cases(400));
    for (std::size_t i = 0; i < m.sections.size(); ++i) {
      m.sections[i].kappa += u * (b.sections[i].kappa - a.sections[i].kappa);
      m.sections[i].phi += u * (b.sections[i].phi - a.sections[i].phi);
    }
    const PreparedArm p = prepare_arm(m, CapModel::round);
    const ArmMeshDistance d = distance(p, sphere), h = distance_from_hint(p, sphere, hint);
    EXPECT_EQ(h.distance, d.distance) << k;
    EXPECT_EQ(h.collision, d.collision) << k;
    hint = h.triangle;
  }
}
