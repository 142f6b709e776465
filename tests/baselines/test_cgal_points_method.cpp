// cgal-points:N: the covering radii hold (random surface points lie within them of a sample), the
// arm's lower bound ρ holds, the object's cloud meets the spacing rule (r_o ≤ r_a,i/4) or says the
// cap bound it, the dual-tree queries give exactly the brute-force closest pair, surface contact is
// never missed, d_exact ≤ d_cgal ≤ d_exact + r_a + r_o, false alarms only within r_a + r_o, and
// the error shrinks with N. What every baseline shares is in test_every_baseline.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>

#include "baseline_scenes.h"
#include "cdecom/error.h"
#include "cdecom/io/arm_description.h"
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

// A random point on the mesh's surface (uniform in each triangle, triangles in turn).
Vec3 random_mesh_point(const TriangleMesh& mesh, int k, std::mt19937_64& g) {
  const auto& t = mesh.triangles[k % mesh.triangles.size()];
  double u = uniform(g), v = uniform(g);
  if (u + v > 1) u = 1 - u, v = 1 - v;
  return mesh.vertices[t[0]] + u * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
         v * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
}

// datasets/arms/octarm.json, the method's nominal arm.
ArmDescription octarm_description() {
  return parse_arm_description(R"({"sections": [
      {"radius": 0.045, "length_min": 0.25, "length_max": 0.40, "curvature_max": 8},
      {"radius": 0.035, "length_min": 0.20, "length_max": 0.35, "curvature_max": 10},
      {"radius": 0.025, "length_min": 0.15, "length_max": 0.30, "curvature_max": 12}]})",
                               "test");
}

// A configuration within the description's ranges (s in [length_min, length_max], or
// [s_lo, s_hi] where a range is missing; |κ| ≤ curvature_max, or ≤ 0.9/w).
Arm random_arm(const ArmDescription& d, std::mt19937_64& g, double s_lo = 0.05, double s_hi = 0.5) {
  const double pi = std::acos(-1.0);
  Arm arm;
  for (const SectionShape& sh : d.sections) {
    const double lo = sh.length_min.value_or(s_lo), hi = sh.length_max.value_or(s_hi);
    const double kmax = sh.curvature_max.value_or(0.9 / sh.radius);
    arm.sections.push_back({(2 * uniform(g) - 1) * kmax, lo + (hi - lo) * uniform(g), (2 * uniform(g) - 1) * pi, sh.radius});
  }
  return arm;
}

Arm one_section(const Arm& arm, std::size_t i) {
  Arm a;
  a.sections = {arm.sections[i]};
  return a;
}

// The smallest squared distance over every (arm sample, object sample) pair, summed as the
// method sums it.
double brute_force_closest2(const std::vector<Vec3>& a, const std::vector<Vec3>& o) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : a)
    for (const Vec3& q : o) {
      const double dx = p.x() - q.x(), dy = p.y() - q.y(), dz = p.z() - q.z();
      best = std::min(best, dx * dx + dy * dy + dz * dz);
    }
  return best;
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
  for (int k = 0; k < 3000; ++k) worst = std::max(worst, nearest(random_mesh_point(mesh, k, g), cloud));
  EXPECT_LE(worst, r);
  EXPECT_GT(worst, 0.3 * r);
  EXPECT_GE(mesh_sample_count_bound(mesh, h), cloud.size());
}

// ρ(w, s) bounds every section's covering radius from below (any κ, any length ≥ s), and is not
// vacuous. The spacing rule rests on it.
TEST(CgalPointsMethod, ArmRadiusLowerBoundHolds) {
  std::mt19937_64 g(17);
  const ArmDescription d = octarm_description();
  for (const CapModel caps : {CapModel::flat, CapModel::round})
    for (const int n : {24, 60, 500, 2000, 8000}) {
      double loosest = 0;
      for (int c = 0; c < 40; ++c) {
        const Arm arm = random_arm(d, g);
        for (std::size_t i = 0; i < arm.sections.size(); ++i) {
          std::vector<Vec3> cloud;
          const double r = sample_arm_surface(one_section(arm, i), caps, n, cloud);
          const Section& s = arm.sections[i];
          const double at_s = arm_radius_lower_bound(s.w, s.s, caps, n);
          EXPECT_LE(at_s, r) << "n=" << n << " w=" << s.w << " s=" << s.s << " kappa=" << s.kappa;
          EXPECT_LE(arm_radius_lower_bound(s.w, *d.sections[i].length_min, caps, n), at_s);  // grows with s
          EXPECT_LE(arm_radius_lower_bound(s.w, 0.0, caps, n), at_s);
          loosest = std::max(loosest, r / at_s);
        }
      }
      EXPECT_LT(loosest, 3.0) << "n=" << n;  // a bound, but a useful one
    }
  // Short sections (s below the spacing: one ring interval) and thin ones (m = 3).
  for (const double s : {0.001, 0.01, 0.05})
    for (const double w : {0.002, 0.02}) {
      Arm arm;
      arm.sections = {{5.0, s, 0.0, w}};
      std::vector<Vec3> cloud;
      EXPECT_LE(arm_radius_lower_bound(w, s, CapModel::flat, 24), sample_arm_surface(arm, CapModel::flat, 24, cloud));
    }
}

// Without prepare_arm the object is sampled for the nominal arm (OctArm): its covering radius
// holds against random surface points and is at most 1/4 of every section's radius of every
// configuration within the arm's ranges.
TEST(CgalPointsMethod, ObjectCloudMeetsTheRuleForTheNominalArm) {
  const TriangleMesh mesh = make_sphere_with_triangles(Vec3(0.1, 0.2, 0.3), 0.05, 2000);
  std::mt19937_64 g(23);
  const ArmDescription d = octarm_description();
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    CgalPointsMethod m(400, caps);
    m.prepare(mesh);
    const double f = CgalPointsMethod::kObjectRadiusFraction;
    EXPECT_EQ(f, 0.25);
    EXPECT_FALSE(m.object_spacing_capped());
    EXPECT_EQ(m.object_spacing(), m.object_spacing_target());
    EXPECT_DOUBLE_EQ(m.reference_arm_radius(), arm_radius_lower_bound(0.025, 0.15, caps, 400));  // thinnest section
    EXPECT_LE(m.object_radius(), f * m.reference_arm_radius() * (1 + 1e-12));
    const std::vector<Vec3> cloud = m.object_points();
    EXPECT_EQ(cloud.size(), m.object_point_count());
    double worst = 0;
    for (int k = 0; k < 3000; ++k) worst = std::max(worst, nearest(random_mesh_point(mesh, k, g), cloud));
    EXPECT_LE(worst, m.object_radius());
    EXPECT_GT(worst, 0.3 * m.object_radius());
    for (int c = 0; c < 50; ++c) {
      const Arm arm = random_arm(d, g);
      for (std::size_t i = 0; i < arm.sections.size(); ++i) {
        std::vector<Vec3> section_cloud;
        EXPECT_LE(m.object_radius(), f * sample_arm_surface(one_section(arm, i), caps, 400, section_cloud)) << i;
      }
      m.set_configuration(arm);
      EXPECT_LE(m.object_radius(), f * m.arm_radius());
    }
    std::cout << to_string(caps) << " N=400: object spacing " << m.object_spacing() << " m, r_o " << m.object_radius()
              << " m, " << cloud.size() << " points; rho_ref " << m.reference_arm_radius() << " m\n";
  }
}

// prepare_arm before or after prepare gives the same cloud; a thinner arm gets a finer cloud; a
// description without lengths takes the bound over all lengths. The rule holds for each.
TEST(CgalPointsMethod, PrepareArmSetsTheSpacingInEitherOrder) {
  const TriangleMesh mesh = make_sphere_with_triangles(Vec3(0, 0, 0.5), 0.06, 1000);
  const ArmDescription thin = parse_arm_description(
      R"({"sections": [{"radius": 0.012, "length_min": 0.1, "length_max": 0.2, "curvature_max": 20},
                       {"radius": 0.008, "length_min": 0.08, "length_max": 0.15, "curvature_max": 30}]})",
      "test");
  const ArmDescription no_lengths = parse_arm_description(R"({"sections": [{"radius": 0.03}, {"radius": 0.02}]})", "test");
  std::mt19937_64 g(29);
  CgalPointsMethod nominal(300, CapModel::flat);
  nominal.prepare(mesh);
  for (const ArmDescription* d : {&thin, &no_lengths}) {
    CgalPointsMethod before(300, CapModel::flat), after(300, CapModel::flat);
    before.prepare_arm(*d);
    before.prepare(mesh);
    after.prepare(mesh);
    EXPECT_EQ(after.object_point_count(), nominal.object_point_count());
    after.prepare_arm(*d);  // resamples here
    EXPECT_EQ(after.object_point_count(), before.object_point_count());
    EXPECT_EQ(after.object_spacing(), before.object_spacing());
    EXPECT_EQ(after.object_radius(), before.object_radius());
    EXPECT_LT(after.object_spacing(), nominal.object_spacing());
    EXPECT_GT(after.object_point_count(), nominal.object_point_count());
    for (int c = 0; c < 50; ++c) {
      const Arm arm = random_arm(*d, g, 0.01, 0.6);
      for (std::size_t i = 0; i < arm.sections.size(); ++i) {
        std::vector<Vec3> cloud;
        EXPECT_LE(after.object_radius(), 0.25 * sample_arm_surface(one_section(arm, i), CapModel::flat, 300, cloud));
      }
    }
  }
  CgalPointsMethod m(300, CapModel::flat);
  EXPECT_THROW(m.prepare_arm(ArmDescription{}), InputError);
  ArmDescription bad = thin;
  bad.sections[1].radius = 0;
  EXPECT_THROW(m.prepare_arm(bad), InputError);
}

// A cap that binds: the spacing is the smallest under it (a slightly finer lattice would exceed
// it), the method says so, and the covering radius is still the true one.
TEST(CgalPointsMethod, ObjectCapBindsAndSaysSo) {
  const TriangleMesh mesh = make_sphere_with_triangles(Vec3(0, 0, 0.4), 0.2, 2000);
  std::mt19937_64 g(31);
  for (const std::size_t cap : {std::size_t{20000}, std::size_t{100000}}) {
    CgalPointsMethod m(2000, CapModel::flat, cap);
    m.prepare(mesh);
    EXPECT_TRUE(m.object_spacing_capped());
    EXPECT_GT(m.object_spacing(), m.object_spacing_target());
    EXPECT_LE(mesh_sample_count_bound(mesh, m.object_spacing()), cap);
    EXPECT_GT(mesh_sample_count_bound(mesh, m.object_spacing() * (1 - 1e-6)), cap);
    EXPECT_LE(m.object_point_count(), cap);
    EXPECT_GT(m.object_radius(), 0.25 * m.reference_arm_radius());  // the rule is not met, as said
    EXPECT_LE(m.object_radius(), m.object_spacing() / std::sqrt(3.0) * (1 + 1e-12));
    const std::vector<Vec3> cloud = m.object_points();
    double worst = 0;
    for (int k = 0; k < 2000; ++k) worst = std::max(worst, nearest(random_mesh_point(mesh, k, g), cloud));
    EXPECT_LE(worst, m.object_radius());
  }
  CgalPointsMethod m(2000, CapModel::flat);  // the default cap: this sphere fits
  m.prepare(mesh);
  EXPECT_FALSE(m.object_spacing_capped());
  EXPECT_LE(m.object_point_count(), CgalPointsMethod::kDefaultMaxObjectPoints);
  // A cap below three points per triangle: the vertices alone, at the longest edge's spacing.
  CgalPointsMethod tiny(2000, CapModel::flat, 100);
  tiny.prepare(mesh);
  EXPECT_TRUE(tiny.object_spacing_capped());
  EXPECT_LE(tiny.object_point_count(), mesh.vertices.size());
  for (const Vec3& p : tiny.object_points()) EXPECT_EQ(nearest(p, mesh.vertices), 0.0);
}

// The dual-tree queries against every pair: collide() is exactly "some pair ≤ r_a + r_o",
// closest_pair_distance() exactly the smallest pair, distance() 0 or that, on cases on both
// sides of the threshold, both cap models.
TEST(CgalPointsMethod, QueriesMatchTheBruteForceClosestPair) {
  std::vector<Case> cases = near_contact_cases(60, 0.06, 37);
  const Arm arm = octarm();
  cases.push_back({arm, crossing_box(arm)});
  cases.push_back({arm, far_object()});
  for (const CapModel caps : {CapModel::flat, CapModel::round})
    for (const int n : {100, 300}) {
      CgalPointsMethod m(n, caps);
      int hits = 0, misses = 0;
      for (const Case& c : cases) {
        m.prepare(c.object);
        m.set_configuration(c.arm);
        const double r = m.arm_radius() + m.object_radius();
        const double best2 = brute_force_closest2(m.arm_points(), m.object_points());
        const bool truth = best2 <= r * r;
        EXPECT_EQ(m.collide(), truth);
        EXPECT_EQ(m.closest_pair_distance(), std::sqrt(best2));
        EXPECT_EQ(*m.distance(), truth ? 0.0 : std::sqrt(best2));
        (truth ? hits : misses)++;
      }
      EXPECT_GT(hits, 10);  // both sides of the threshold are exercised
      EXPECT_GT(misses, 10);
    }
}

// Against exact on configurations on both sides of contact (both cap models): the distance
// bracket, no missed contact, false alarms only within r_a + r_o, collide() == (distance() == 0).
TEST(CgalPointsMethod, ErrorBoundAgainstExact) {
  std::vector<Case> cases = near_contact_cases(80, 0.008, 41);
  for (const Case& c : near_contact_cases(40, 0.03, 43)) cases.push_back(c);
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    auto exact = make_method("exact", caps);
    for (const int n : {200, 2000}) {
      CgalPointsMethod m(n, caps);
      int colliding = 0, false_alarms = 0, misses = 0;
      double worst_excess = 0;
      for (const Case& c : cases) {
        exact->prepare(c.object);
        exact->set_configuration(c.arm);
        m.prepare(c.object);
        m.set_configuration(c.arm);
        const double d = *exact->distance(), ds = m.closest_pair_distance(), r = m.arm_radius() + m.object_radius();
        const bool t = exact->collide(), p = m.collide();
        EXPECT_EQ(t, d == 0);
        EXPECT_GE(ds, d - 1e-9);     // samples lie on the surfaces
        EXPECT_LE(ds, d + r);        // every surface point is within r_a (r_o) of a sample
        EXPECT_EQ(p, *m.distance() == 0);
        if (t) {
          EXPECT_TRUE(p) << "missed surface contact";  // no containment here: surfaces cross
        }
        if (p && !t) {
          EXPECT_LE(d, r) << "false alarm beyond r_a + r_o";
        }
        EXPECT_LE(m.object_radius(), 0.25 * m.arm_radius());
        colliding += t;
        misses += t && !p;
        false_alarms += p && !t;
        worst_excess = std::max(worst_excess, (ds - d) / r);
      }
      std::cout << to_string(caps) << " cgal-points:" << n << ": " << cases.size() << " cases, " << colliding
                << " colliding, " << misses << " misses, " << false_alarms << " false alarms, worst (d_s - d)/(r_a + r_o) "
                << worst_excess << ", r_a " << m.arm_radius() << " m, r_o " << m.object_radius() << " m\n";
      EXPECT_GT(colliding, 20);
      EXPECT_LT(colliding, static_cast<int>(cases.size()) - 20);
    }
  }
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

