// The oracle against the independent §5 cross-check (lattice samples on the mesh surface, exact
// point-to-solid distance of §2, core's winding number for containment; no (I1), no CGAL): the two
// certified brackets must overlap and decided verdicts must agree, both cap models.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "cdecom/groundtruth/cross_check.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/procedural.h"
#include "test_geometry.h"

namespace cdecom {
namespace {

struct Tally {
  int both_decided = 0, collide = 0, free = 0;
};

void compare(const TriangleMesh& mesh, bool closed, const Arm& arm, CapModel caps, double g, Tally& t,
             const std::string& what) {
  const Oracle oracle(mesh, closed);
  const OracleResult o = oracle.evaluate(arm, caps);
  const CrossCheckResult c = cross_check_surface_sampling(mesh, closed, arm, caps, g);
  EXPECT_EQ(o.contained, c.contained) << what;
  EXPECT_LE(o.lo, c.hi + 1e-12) << what << " oracle [" << o.lo << ", " << o.hi << "] cross [" << c.lo << ", " << c.hi << "]";
  EXPECT_LE(c.lo, o.hi + 1e-12) << what << " oracle [" << o.lo << ", " << o.hi << "] cross [" << c.lo << ", " << c.hi << "]";
  if (o.verdict != Verdict::unresolved && c.verdict != Verdict::unresolved) {
    EXPECT_EQ(o.verdict, c.verdict) << what;
    ++t.both_decided;
    (o.verdict == Verdict::collide ? t.collide : t.free)++;
  }
}

// Random two-section arms with small triangles scattered within ±0.03 of the tube surface.
TEST(OracleCrossCheck, RandomTrianglesNearTheTube) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    Tally t;
    for (int k = 0; k < 40; ++k) {
      Arm arm = test::arm_of({{4 * U(rng), 0.3 + 0.1 * U(rng), 3 * U(rng), 0.05},
                                    {5 * U(rng), 0.25 + 0.1 * U(rng), 3 * U(rng), 0.04}});
      const ArmFrames f = forward_kinematics(arm);
      TriangleMesh mesh;
      for (int j = 0; j < 1 + k % 2; ++j) {
        const int i = j % 2;
        const double sig = arm.sections[i].s * (0.5 + 0.6 * U(rng));  // also beyond the ends
        const Vec3 p = backbone_point(f.start[i], arm.sections[i].kappa, sig);
        const Vec3 dir = Vec3(U(rng), U(rng), U(rng)).normalized();
        const Vec3 c = p + (arm.sections[i].w + 0.03 * U(rng)) * dir;
        const int b = static_cast<int>(mesh.vertices.size());
        for (int v = 0; v < 3; ++v) mesh.vertices.push_back(c + 0.02 * Vec3(U(rng), U(rng), U(rng)));
        mesh.triangles.push_back({b, b + 1, b + 2});
      }
      compare(mesh, false, arm, caps, 4e-4, t, std::string(to_string(caps)) + " case " + std::to_string(k));
    }
    // Not vacuous: most cases decided by both, with both outcomes present.
    EXPECT_GE(t.both_decided, 20) << to_string(caps);
    EXPECT_GE(t.collide, 5) << to_string(caps);
    EXPECT_GE(t.free, 5) << to_string(caps);
  }
}

// A closed coarse sphere: containment (arm base inside) and surface contact from outside.
TEST(OracleCrossCheck, ClosedSphereWithContainment) {
  const TriangleMesh sphere = make_sphere(Vec3(0.05, 0, 0.45), 0.2, 12, 7);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    Tally t;
    for (int k = 0; k < 16; ++k) {
      Arm arm = test::arm_of({{6 * U(rng), 0.3 + 0.05 * U(rng), 3 * U(rng), 0.045},
                                    {8 * U(rng), 0.25 + 0.05 * U(rng), 3 * U(rng), 0.035}});
      if (k % 4 == 0) arm.base.translation() = Vec3(0.05, 0, 0.4);  // base inside the sphere
      compare(sphere, true, arm, caps, 1.5e-3, t, std::string(to_string(caps)) + " case " + std::to_string(k));
    }
    EXPECT_GE(t.both_decided, 10) << to_string(caps);
    EXPECT_GE(t.collide, 4) << to_string(caps);
  }
}

// The real teapot scene on its first random configurations (skipped when the dataset is absent).
TEST(OracleCrossCheck, TeapotScene) {
  const std::string path = std::string(CDECOM_SCENE_DIR_FOR_TESTS) + "/teapot.json";
  if (!std::filesystem::exists(std::string(CDECOM_DATASET_CACHE) + "/teapot.dae")) GTEST_SKIP() << "no teapot.dae";
  const Scene scene = load_scene(path);
  const std::vector<Arm> arms = random_configurations(scene.arm, 6, 99);
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    Tally t;
    for (std::size_t k = 0; k < arms.size(); ++k)
      compare(scene.object, scene.closed, arms[k], caps, 2e-3, t, std::string(to_string(caps)) + " config " + std::to_string(k));
    EXPECT_GE(t.both_decided, 3) << to_string(caps);
  }
}

}  // namespace
}  // namespace cdecom
