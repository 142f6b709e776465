// fcl-octree:R:K against the exact method: the bounds its header states (voxels cover the object
// and lie within √3·R of it; the capsule chain errs by its sagitta), the interior of closed objects
// filled and of open ones not, and its bad names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "baseline_scenes.h"
#include "cdecom/error.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

// FCL's shape distances come from libccd's GJK (stops once a step gains < 1e-6 m).
const double kGjk = 3e-6;

double chain_sagitta(const Arm& arm, int k) {
  double h = 0;
  for (const Section& s : arm.sections) {
    const double a = std::abs(s.kappa);
    if (a > 0) h = std::max(h, 2.0 * std::pow(std::sin(a * s.s / k / 4.0), 2) / a);
  }
  return h;
}

std::string error_of(const std::string& spec) {
  try {
    make_method(spec, CapModel::round);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A random configuration of octarm()'s sections (seeded).
Arm random_arm(std::mt19937_64& g) {
  Arm arm = octarm();
  const double pi = std::acos(-1.0);
  for (Section& s : arm.sections) {
    s.kappa = (2 * uniform(g) - 1) * 6;
    s.s = 0.2 + 0.15 * uniform(g);
    s.phi = (2 * uniform(g) - 1) * pi;
  }
  return arm;
}

// One triangle (open: no interior) of edge ~0.15 m, tilted at random, whose plane passes at `gap`
// beyond the tube at a random backbone point.
TriangleMesh slanted_triangle(const Arm& arm, std::mt19937_64& g, double gap) {
  const double pi = std::acos(-1.0);
  const int i = static_cast<int>(uniform(g) * 3) % 3;
  const Frame F = backbone_frame(arm, i, (0.2 + 0.6 * uniform(g)) * arm.sections[i].s);
  const double a = 2 * pi * uniform(g);
  const Vec3 n = std::cos(a) * F.linear().col(0) + std::sin(a) * F.linear().col(1);
  const Vec3 foot = F.translation() + (arm.sections[i].w + gap) * n;
  // Two directions in the plane normal to n, turned by a random angle.
  const Vec3 u0 = n.cross(F.linear().col(2)).normalized(), v0 = n.cross(u0);
  const double b = 2 * pi * uniform(g);
  const Vec3 u = std::cos(b) * u0 + std::sin(b) * v0, v = n.cross(u);
  TriangleMesh t;
  t.vertices = {foot + 0.1 * u, foot - 0.05 * u + 0.087 * v, foot - 0.05 * u - 0.087 * v};
  t.triangles = {{0, 1, 2}};
  return t;
}

}  // namespace

// d_round − h − √3·R ≤ d_octree ≤ d_round + h over 60 tilted open triangles near random arms; the
// voxels' inflation is real (the lower side is approached), and the upper side holds only if
// every voxel a triangle crosses is occupied (a missed voxel leaves a hole the arm sees through).
TEST(FclOctree, DistanceBracketsTheRoundSolidByVoxelAndSagitta) {
  for (const int r_mm : {4, 10}) {
    const double R = r_mm * 1e-3;
    std::mt19937_64 g(20261215);
    auto exact = make_method("exact", CapModel::round);
    auto oct = make_method("fcl-octree:" + std::to_string(r_mm) + ":32", CapModel::round);
    double lowest = 0;
    for (int c = 0; c < 60; ++c) {
      const Arm arm = random_arm(g);
      const TriangleMesh t = slanted_triangle(arm, g, 0.005 + 0.03 * uniform(g));
      for (auto* m : {exact.get(), oct.get()}) {
        m->prepare(t);
        m->set_configuration(arm);
      }
      const double d = *exact->distance(), h = chain_sagitta(arm, 32);
      if (d == 0) continue;  // another section may cross the triangle
      const double o = *oct->distance();
      EXPECT_LE(o, d + h + kGjk) << "R " << r_mm << " case " << c;
      EXPECT_GE(o, d - h - std::sqrt(3.0) * R - kGjk) << "R " << r_mm << " case " << c;
      EXPECT_EQ(oct->collide(), o == 0) << "R " << r_mm << " case " << c;
      lowest = std::min(lowest, (o - d) / R);
    }
    EXPECT_LT(lowest, -0.3) << "R " << r_mm << ": the voxels never came nearer than the triangle";
  }
}

// A closed box is filled (the arm wholly inside collides); the same box with one face removed is
// a surface (not closed), so an arm inside it does not; both match exact, which counts closed
// interiors only.
TEST(FclOctree, FillsClosedObjectsOnly) {
  const Arm arm = octarm();
  TriangleMesh closed = make_box(Vec3(-1.5, -1.5, -1.5), Vec3(1.5, 1.5, 1.5));
  TriangleMesh open = closed;
  open.triangles.resize(open.triangles.size() - 2);  // the last face's two triangles
  for (const char* spec : {"fcl-octree:20:8", "fcl-octree:7:8"}) {
    auto oct = make_method(spec, CapModel::flat);
    auto exact = make_method("exact", CapModel::flat);
    for (const TriangleMesh* mesh : {&closed, &open}) {
      oct->prepare(*mesh);
      exact->prepare(*mesh);
      oct->set_configuration(arm);
      exact->set_configuration(arm);
      EXPECT_EQ(oct->collide(), exact->collide()) << spec << (mesh == &closed ? " closed" : " open");
      EXPECT_EQ(oct->collide(), mesh == &closed) << spec;
    }
  }
}

// An empty object, an invalid arm, names and options.
TEST(FclOctree, NamesAndBadInput) {
  auto oct = make_method("fcl-octree:5", CapModel::flat);
  EXPECT_EQ(oct->name(), "fcl-octree:5:16");  // K defaults to fcl-capsules' 16
  EXPECT_EQ(make_method("fcl-octree:5:3", CapModel::flat)->name(), "fcl-octree:5:3");
  oct->prepare(TriangleMesh{});
  oct->set_configuration(octarm());
  EXPECT_FALSE(oct->collide());
  EXPECT_TRUE(std::isinf(*oct->distance()));
  EXPECT_NE(error_of("fcl-octree").find("millimetres"), std::string::npos);
  EXPECT_NE(error_of("fcl-octree:5:0").find("K (capsules per section"), std::string::npos);
  EXPECT_NE(error_of("fcl-octree:5:x").find("positive integer"), std::string::npos);
  EXPECT_NE(error_of("fcl-octree:5:8:9").find("one option"), std::string::npos);
  // Keys are 16 bits: at 1 mm the map reaches ±32.767 m.
  auto fine = make_method("fcl-octree:1", CapModel::flat);
  EXPECT_THROW(fine->prepare(make_box(Vec3(40, 0, 0), Vec3(41, 1, 1))), InputError);
  // An invalid arm (|κ|w ≥ 1 with flat caps) is an input error and leaves no stale answer.
  fine->prepare(make_box(Vec3(-0.05, -0.05, 0.1), Vec3(0.05, 0.05, 0.2)));
  fine->set_configuration(octarm());
  EXPECT_TRUE(fine->collide());
  Arm bad = octarm();
  bad.sections[0].kappa = 30;
  EXPECT_THROW(fine->set_configuration(bad), InputError);
  EXPECT_FALSE(fine->collide());
}

// The voxels cover the object, so whatever the capsule chain touches on the mesh it touches among
// the voxels too: fcl-capsules:K collides ⇒ fcl-octree:R:K collides. On a 1 cm wall whose faces lie
// exactly on voxel boundaries (x = 0.30, 0.31 with 10 and 5 mm voxels), open (one face removed)
// so that no interior fill hides a lost surface voxel: rounding once dropped those faces from the
// voxels on both sides, and capsules went through the wall unseen.
TEST(FclOctree, CoversWhatTheCapsuleChainTouchesOnAWallOnVoxelBoundaries) {
  TriangleMesh wall = make_box(Vec3(0.30, -1.0, 0.0), Vec3(0.31, 1.0, 1.1));
  wall.triangles.resize(wall.triangles.size() - 2);  // open: surface voxels only
  std::mt19937_64 g(20261216);
  for (const char* spec : {"fcl-octree:10:16", "fcl-octree:5:16"}) {
    auto oct = make_method(spec, CapModel::round);
    auto caps = make_method("fcl-capsules:16", CapModel::round);
    oct->prepare(wall);
    caps->prepare(wall);
    int touching = 0;
    for (int c = 0; c < 400; ++c) {
      const Arm arm = random_arm(g);
      caps->set_configuration(arm);
      if (!caps->collide()) continue;
      ++touching;
      oct->set_configuration(arm);
      EXPECT_TRUE(oct->collide()) << spec << " configuration " << c;
      EXPECT_EQ(*oct->distance(), 0.0) << spec << " configuration " << c;
    }
    EXPECT_GT(touching, 40) << spec << ": too few configurations reach the wall to test anything";
  }
}
