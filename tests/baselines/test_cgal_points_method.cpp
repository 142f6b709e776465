// cgal-points:N: the covering radii hold (random surface points lie within them of a sample),
// surface contact is never missed, the distance bounds the exact one from above and its error
// shrinks with N. What every baseline shares is in test_every_baseline.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>

#include "baseline_scenes.h"
#include "cdecom/error.h"
#include "cgal_points_method.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

double nearest(const Vec3& p, const std::vector<Vec3>& cloud) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& q : cloud) best = std::min(best, (p - q).squaredNorm());
  return std::sqrt(best);
}

// A random point on section i's closed surface: tube, or its start/end cap.
Vec3 random_surface_point(const Arm& arm, int i, CapModel caps, std::mt19937_64& g) {
  const double pi = std::acos(-1.0);
  const Section& s = arm.sections[i];
  const double part = uniform(g), a = 2 * pi * uniform(g);
  const double sigma = part < 0.6 ? s.s * uniform(g) : (part < 0.8 ? 0.0 : s.s);
  const Frame F = backbone_frame(arm, i, sigma);
  const Vec3 x = F.linear().col(0), y = F.linear().col(1), z = F.linear().col(2);
  const Vec3 ring = std::cos(a) * x + std::sin(a) * y;
  if (part < 0.6) return F.translation() + s.w * ring;
  if (caps == CapModel::flat) return F.translation() + s.w * std::sqrt(uniform(g)) * ring;
  const double lat = 0.5 * pi * uniform(g), sign = part < 0.8 ? -1.0 : 1.0;
  return F.translation() + s.w * (std::cos(lat) * ring + sign * std::sin(lat) * z);
}

}  // namespace

TEST(CgalPointsMethod, ArmCoveringRadiusHolds) {
  std::mt19937_64 g(3);
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    for (const int n : {50, 400}) {
      const Arm arm = octarm();
      std::vector<Vec3> cloud;
      const double r = sample_arm_surface(arm, caps, n, cloud);
      // About n per section (ceilings round up).
      EXPECT_GE(cloud.size(), 3u * n * 8 / 10);
      EXPECT_LE(cloud.size(), 3u * n * 16 / 10);
      double worst = 0;
      for (int k = 0; k < 3000; ++k) worst = std::max(worst, nearest(random_surface_point(arm, k % 3, caps, g), cloud));
      EXPECT_LE(worst, r) << to_string(caps) << " n=" << n;
      EXPECT_GT(worst, 0.3 * r) << "radius far too loose";  // it is a bound, but not a vacuous one
    }
  }
}

TEST(CgalPointsMethod, ObjectCoveringRadiusHolds) {
  const TriangleMesh mesh = make_sphere_with_triangles(Vec3(0.1, 0.2, 0.3), 0.2, 300);
  std::vector<Vec3> cloud;
  const double h = 0.02, r = sample_mesh_surface(mesh, h, cloud);
  EXPECT_LE(r, h / std::sqrt(3.0) + 1e-15);
  std::mt19937_64 g(5);
  double worst = 0;
  for (int k = 0; k < 3000; ++k) {
    const auto& t = mesh.triangles[k % mesh.triangles.size()];
    double u = uniform(g), v = uniform(g);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Vec3 p = mesh.vertices[t[0]] + u * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                   v * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    worst = std::max(worst, nearest(p, cloud));
  }
  EXPECT_LE(worst, r);
  EXPECT_GT(worst, 0.3 * r);
}

TEST(CgalPointsMethod, DistanceErrorShrinksWithN) {
  // Spheres 1-2 cm from the tube (one scene alone can be lucky at a coarse N: average over 12).
  std::vector<Case> scenes;
  for (const Case& c : near_contact_cases(80, 0.02, 13)) {
    auto exact = make_method("exact", CapModel::flat);
    exact->prepare(c.object);
    exact->set_configuration(c.arm);
    if (*exact->distance() > 0.01 && scenes.size() < 12) scenes.push_back(c);
  }
  ASSERT_EQ(scenes.size(), 12u);
  auto exact = make_method("exact", CapModel::flat);
  double previous = std::numeric_limits<double>::infinity();
  for (const int n : {100, 400, 1600, 6400}) {
    CgalPointsMethod m(n, CapModel::flat);
    double sum = 0;
    for (const Case& c : scenes) {
      exact->prepare(c.object);
      exact->set_configuration(c.arm);
      m.prepare(c.object);
      m.set_configuration(c.arm);
      const double error = m.closest_pair_distance() - *exact->distance();
      EXPECT_GE(error, -1e-12);  // samples lie on the surfaces: never below the true separation
      EXPECT_LE(error, m.arm_radius() + m.object_radius());
      sum += error;
    }
    std::cout << "cgal-points:" << n << " mean distance error " << sum / scenes.size() << " m over "
              << scenes.size() << " scenes\n";
    EXPECT_LT(sum / scenes.size(), previous);
    previous = sum / scenes.size();
  }
  EXPECT_LT(previous, 0.001);
}

TEST(CgalPointsMethod, NeverMissesSurfaceContactAndFalseAlarmsShrink) {
  // A wider band than the mesh tests: the collision threshold r_a + r_o is centimetres at small N.
  const std::vector<Case> cases = near_contact_cases(100, 0.02, 11);
  auto exact = make_method("exact", CapModel::flat);
  int previous = std::numeric_limits<int>::max(), hits = 0;
  for (const int n : {200, 3200}) {
    CgalPointsMethod m(n, CapModel::flat);
    int false_alarms = 0, misses = 0;
    hits = 0;
    for (const Case& c : cases) {
      m.prepare(c.object);
      m.set_configuration(c.arm);
      exact->prepare(c.object);
      exact->set_configuration(c.arm);
      const bool t = exact->collide(), p = m.collide();
      hits += t;
      misses += t && !p;
      false_alarms += p && !t;
    }
    std::cout << "cgal-points:" << n << " near contact (" << cases.size() << " cases, " << hits << " colliding): "
              << misses << " misses, " << false_alarms << " false alarms, threshold " << m.arm_radius() + m.object_radius() << " m\n";
    EXPECT_EQ(misses, 0);  // every contact here crosses surfaces, which the radii cover
    EXPECT_LT(false_alarms, previous);
    previous = false_alarms;
  }
  EXPECT_GT(hits, 20);
  EXPECT_LT(hits, 80);
}

