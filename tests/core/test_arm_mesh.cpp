// Whole-arm queries against objects (design note §4.4, §5, §6): the cap, joint, whole-arm and
// containment scenarios with analytic answers, and property tests (rigid motion, split
// invariance, flat ⊂ round, the independent mesh-sampling oracle of §5).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "cdecom/distance/disc_triangle.h"
#include "cdecom/distance/point_solid.h"
#include "cdecom/distance/point_triangle.h"
#include "cdecom/error.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/query/arm_mesh.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

namespace {

const double r2 = std::sqrt(0.5);
const Vec3 kA(r2 - 1, 0, r2);
const CapModel kBoth[] = {CapModel::flat, CapModel::round};

ExactObject object_of(std::initializer_list<std::array<Vec3, 3>> tris) { return prepare_object(soup(tris)); }

double dist(const Arm& arm, CapModel caps, const ExactObject& o) { return distance(arm, caps, o).distance; }

// Backbone distance of a single-section arm to an object, read off through a thin tube: for
// w below the backbone distance, distance = d_Γ − w exactly (round model); 0 when it pierces.
double backbone_distance(Arm arm, const ExactObject& o) {
  arm.sections[0].w = 1e-6;
  const ArmMeshDistance d = distance(arm, CapModel::round, o);
  return d.collision ? 0.0 : d.distance + 1e-6;
}

}  // namespace

TEST(DiscTriangle, AgainstPolarSamplingOfTheDisc) {
  // §4.4 flat clearance: edge crossing, vertex–disc δ_D, rim through the kernel. A polar lattice
  // of step h on the disc has covering radius ≤ h, so d ≤ D_h ≤ d + h.
  std::mt19937_64 rng(45);
  std::uniform_real_distribution<double> u(0, 1);
  int zero = 0;
  for (int c = 0; c < cases(1000); ++c) {
    const Disc disc{0.2 * random_unit(rng), random_unit(rng), 0.05 + 0.1 * u(rng)};
    const Vec3 centre = disc.centre + 0.3 * u(rng) * random_unit(rng);
    const Vec3 a = centre + 0.2 * random_unit(rng), b = centre + 0.2 * random_unit(rng), cc = centre + 0.2 * random_unit(rng);
    const DiscTriangleResult r = distance_disc_triangle(disc, a, b, cc);
    const double h = 0.002;
    const Vec3 e1 = disc.normal.unitOrthogonal(), e2 = disc.normal.cross(e1);
    double dh = INFINITY;
    for (int i = 0; i * h <= disc.radius + 1e-15; ++i) {
      const double rad = std::min(i * h, disc.radius);
      const int m = std::max(1, static_cast<int>(std::ceil(2 * kPi * rad / h)));
      for (int j = 0; j < m; ++j) {
        const Vec3 p = disc.centre + rad * (std::cos(2 * kPi * j / m) * e1 + std::sin(2 * kPi * j / m) * e2);
        dh = std::min(dh, distance_point_triangle(p, a, b, cc));
      }
    }
    const Vec3 rim = disc.centre + disc.radius * e1;  // the last ring may stop short of the rim
    dh = std::min(dh, distance_point_triangle(rim, a, b, cc));
    EXPECT_LE(r.distance, dh + 1e-14) << c;
    EXPECT_GE(r.distance, dh - h - 1e-14) << c;
    // The reported pair realises the distance and lies on the disc and the triangle.
    EXPECT_NEAR((r.on_disc - r.on_triangle).norm(), r.distance, 1e-14);
    EXPECT_LT(distance_point_disc(r.on_disc, disc), 1e-14);
    EXPECT_LT(distance_point_triangle(r.on_triangle, a, b, cc), 1e-14);
    zero += r.distance == 0;
  }
  EXPECT_GT(zero, cases(1000) / 20);
}

TEST(DiscTriangle, CutFormsGiveTheUncutResultBelowTheCut) {
  // The cut forms (disc_triangle.h): with the rim given, or built only when its circle could beat
  // the vertices and the cut. At or below the cut they equal the uncut result exactly (distance and
  // pair); above it they report a distance above the cut.
  std::mt19937_64 rng(46);
  std::uniform_real_distribution<double> u(0, 1);
  int vertices_win = 0, below = 0, above = 0;
  for (int c = 0; c < cases(3000); ++c) {
    const Disc disc{0.2 * random_unit(rng), random_unit(rng), 0.05 + 0.1 * u(rng)};
    const Vec3 centre = disc.centre + 0.4 * u(rng) * random_unit(rng);
    const double size = c % 2 ? 0.05 : 0.2;
    const Vec3 a = centre + size * random_unit(rng), b = centre + size * random_unit(rng), cc = centre + size * random_unit(rng);
    const std::array<SubArc, 4> rim = disc_rim(disc);
    const DiscTriangleResult exact = distance_disc_triangle(disc, rim, a, b, cc);
    // The candidates before the rim: the result when the rim is skipped.
    double vertices = INFINITY;
    for (const Vec3* v : {&a, &b, &cc}) vertices = std::min(vertices, distance_point_disc(*v, disc));
    vertices_win += exact.distance > 0 && exact.distance == vertices;
    for (double f : {0.0, 0.5, 0.999, 1.0, 1.001, 2.0, double{INFINITY}}) {
      const double upper = std::isinf(f) ? f : f * exact.distance;
      for (int form = 0; form < 2; ++form) {
        const DiscTriangleResult r =
            form == 0 ? distance_disc_triangle(disc, rim, a, b, cc, upper) : distance_disc_triangle(disc, a, b, cc, upper);
        if (exact.distance <= upper) {
          ++below;
          EXPECT_EQ(r.distance, exact.distance) << c << " f " << f << " form " << form;
          EXPECT_EQ(r.on_disc, exact.on_disc) << c;
          EXPECT_EQ(r.on_triangle, exact.on_triangle) << c;
        } else {
          ++above;
          EXPECT_GT(r.distance, upper) << c << " f " << f << " form " << form;
        }
      }
    }
  }
  EXPECT_GT(vertices_win, cases(3000) / 10);  // where the rim may be skipped
  EXPECT_GT(below, 0);
  EXPECT_GT(above, 0);
}

TEST(ArmMesh, U6EndCapMatters) {
  const Arm arm = arm_of({{0, 1, 0, 0.1}});
  for (double delta : {0.05, -0.05}) {
    const ExactObject o = object_of({{Vec3(-1, -1, 1 + delta), Vec3(1, -1, 1 + delta), Vec3(0, 2, 1 + delta)}});
    EXPECT_NEAR(backbone_distance(arm, o), std::max(delta, 0.0), 1e-14);
    EXPECT_TRUE(collide(arm, CapModel::round, o));
    EXPECT_EQ(collide(arm, CapModel::flat, o), delta < 0);
    EXPECT_NEAR(dist(arm, CapModel::flat, o), std::max(delta, 0.0), 1e-14);
    EXPECT_EQ(dist(arm, CapModel::round, o), 0.0);
  }
}

TEST(ArmMesh, U7TiltedPlaneCutsTheEndDiscRim) {
  const Arm arm = arm_of({{0, 1, 0, 0.1}});
  auto face = [](double c) { return object_of({{Vec3(-1, -1, c + 1), Vec3(1, -1, c - 1), Vec3(0, 2, c)}}); };
  const ExactObject o107 = face(1.07), o112 = face(1.12);
  EXPECT_NEAR(backbone_distance(arm, o107), 0.049497474683058, 1e-13);  // 0.07/√2
  EXPECT_TRUE(collide(arm, CapModel::round, o107));
  EXPECT_TRUE(collide(arm, CapModel::flat, o107));
  EXPECT_NEAR(backbone_distance(arm, o112), 0.084852813742386, 1e-13);  // 0.12/√2
  EXPECT_TRUE(collide(arm, CapModel::round, o112));
  EXPECT_FALSE(collide(arm, CapModel::flat, o112));
  // The rim point (0.1, 0, 1) is nearest the plane x + z = 1.12: (1.12 − 1.1)/√2.
  EXPECT_NEAR(dist(arm, CapModel::flat, o112), 0.02 * r2, 1e-14);
  const ArmMeshDistance r = distance(arm, CapModel::flat, o112);
  EXPECT_NEAR((r.on_arm - Vec3(0.1, 0, 1)).norm(), 0, 1e-12);
}

TEST(ArmMesh, U12EndCapsOfTheDefaultArm) {
  const Arm arm = default_arm();
  const ExactObject below = object_of({{Vec3(-1, -1, -.05), Vec3(1, -1, -.05), Vec3(0, 2, -.05)}});
  const ExactObject beyond = object_of({{Vec3(-1.05, 1, .5), Vec3(-1.05, -1, .5), Vec3(-1.05, 0, 2)}});
  for (const ExactObject* o : {&below, &beyond}) {
    EXPECT_NEAR(backbone_distance(arm, *o), 0.05, 1e-14);
    EXPECT_TRUE(collide(arm, CapModel::round, *o));
    EXPECT_FALSE(collide(arm, CapModel::flat, *o));
    EXPECT_NEAR(dist(arm, CapModel::flat, *o), 0.05, 1e-14);
  }
}

TEST(ArmMesh, U21SpindleRoundCollidesFlatIsInputError) {
  const Arm arm = arm_of({{1.0, kPi / 2, 0.0, 1.5}});
  const Vec3 p = Vec3(-1, 0, 0) + 0.3 * Vec3(std::cos(1.25 * kPi), 0, std::sin(1.25 * kPi));
  const ExactObject o = object_of({{p, p + Vec3(1e-3, 0, 0), p + Vec3(0, 1e-3, 0)}});
  EXPECT_NEAR(backbone_distance(arm, o), 1.2305544, 1e-3);
  EXPECT_TRUE(collide(arm, CapModel::round, o));
  EXPECT_THROW(collide(arm, CapModel::flat, o), InputError);
  EXPECT_THROW(distance(arm, CapModel::flat, o), InputError);
  EXPECT_THROW(prepare_arm(arm, CapModel::flat), InputError);
}

TEST(ArmMesh, U22JointWithARadiusStep) {
  const Arm arm = arm_of({{0, 1, 0, 0.2}, {0, 1, 0, 0.1}});
  const ExactObject o = object_of({{Vec3(.12, -.05, 1.05), Vec3(.3, -.05, 1.05), Vec3(.12, .05, 1.05)}});
  EXPECT_FALSE(collide(arm, CapModel::flat, o));
  EXPECT_TRUE(collide(arm, CapModel::round, o));
  const ArmMeshDistance f = distance(arm, CapModel::flat, o);
  EXPECT_NEAR(f.distance, 0.02, 1e-14);  // the wall of section 2 (section 1's disc is at 0.05)
  EXPECT_EQ(f.section, 1);
  // Round: the ball of section 1 around (0,0,1) reaches 0.13 < 0.2.
  const ArmMeshDistance r = distance(arm, CapModel::round, o);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.distance, 0.0);
  const Arm only1 = arm_of({{0, 1, 0, 1e-6}});
  EXPECT_NEAR(distance(only1, CapModel::round, o).distance + 1e-6, 0.13, 1e-14);
}

TEST(ArmMesh, U23ContainmentInBothDirections) {
  const Arm arm = default_arm();
  const ExactObject box = prepare_object(make_box(Vec3(-5, -5, -5), Vec3(5, 5, 5)));
  ASSERT_TRUE(box.closed);
  for (CapModel caps : kBoth) {
    QueryOptions surface_only;
    surface_only.containment = false;
    EXPECT_FALSE(collide(arm, caps, box, surface_only));
    EXPECT_GT(distance(arm, caps, box, surface_only).distance, 3.8);
    EXPECT_TRUE(collide(arm, caps, box));
    const ArmMeshDistance d = distance(arm, caps, box);
    EXPECT_TRUE(d.collision);
    EXPECT_EQ(d.distance, 0.0);
    EXPECT_EQ(d.triangle, -1);
    QueryOptions brute;
    brute.traversal = Traversal::brute_force;
    EXPECT_TRUE(collide(arm, caps, box, brute));
    // The same box as an open soup (one face removed) has no inside.
    TriangleMesh open = make_box(Vec3(-5, -5, -5), Vec3(5, 5, 5));
    open.triangles.pop_back();
    EXPECT_FALSE(collide(arm, caps, prepare_object(open)));
  }
  // A small face inside the tube near a: backbone distance .01/√3.
  const ExactObject small = object_of({{kA + Vec3(.01, 0, 0), kA + Vec3(0, .01, 0), kA + Vec3(0, 0, .01)}});
  for (CapModel caps : kBoth) {
    EXPECT_TRUE(collide(arm, caps, small));
    const ArmMeshDistance d = distance(arm, caps, small);
    EXPECT_TRUE(d.collision);
    EXPECT_TRUE(point_in_arm(d.on_object, arm, caps));
    Arm thin = arm;
    thin.sections[0].w = 0.005;
    EXPECT_NEAR(distance(thin, caps, small).distance, 0.01 / std::sqrt(3.0) - 0.005, 1e-14);
  }
  // A closed object wholly inside the arm is caught by its faces.
  const ExactObject tiny_box = prepare_object(make_box(kA - Vec3::Constant(0.01), kA + Vec3::Constant(0.01)));
  for (CapModel caps : kBoth) {
    QueryOptions surface_only;
    surface_only.containment = false;
    EXPECT_TRUE(collide(arm, caps, tiny_box, surface_only));
  }
}

TEST(ArmMesh, EmptyObjectAndBadArms) {
  const ExactObject empty = prepare_object(TriangleMesh{});
  EXPECT_FALSE(collide(default_arm(), CapModel::flat, empty));
  EXPECT_EQ(distance(default_arm(), CapModel::round, empty).distance, INFINITY);
  EXPECT_THROW(collide(arm_of({{1, -1, 0, 0.1}}), CapModel::round, empty), InputError);
  EXPECT_THROW(collide(Arm{}, CapModel::round, empty), InputError);
}

TEST(ArmMesh, U5SplitInvarianceDefaultSetup) {
  // One section (1, π/2) against two (1, π/4) on random triangles near the arc: identical d.
  std::mt19937_64 rng(51);
  const Arm one = default_arm();
  const Arm two = arm_of({{1.0, kPi / 4, 0.0, 0.1}, {1.0, kPi / 4, 0.0, 0.1}});
  int positive = 0;
  for (int c = 0; c < cases(2000); ++c) {
    const ExactObject o = prepare_object(random_triangles_near(rng, one, 1, 0.3));
    for (CapModel caps : kBoth) {
      const double d1 = dist(one, caps, o), d2 = dist(two, caps, o);
      EXPECT_NEAR(d1, d2, 1e-14) << "case " << c;
      EXPECT_EQ(collide(one, caps, o), collide(two, caps, o));
      positive += d1 > 0;
    }
  }
  EXPECT_GT(positive, cases(2000) / 2);
}

TEST(ArmMesh, PropertySplitInvariance) {
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> u(0, 1);
  int hits = 0;
  for (int c = 0; c < cases(10000); ++c) {
    const Arm arm = random_arm(rng);
    const ExactObject o = prepare_object(random_triangles_near(rng, arm, 2, 0.15));
    Arm split = arm;
    const std::size_t i = static_cast<std::size_t>(u(rng) * arm.sections.size()) % arm.sections.size();
    Section a = arm.sections[i], b = arm.sections[i];
    a.s /= 2, b.s /= 2, b.phi = 0;
    split.sections[i] = a;
    split.sections.insert(split.sections.begin() + static_cast<long>(i) + 1, b);
    const CapModel caps = kBoth[c % 2];
    const ArmMeshDistance d1 = distance(arm, caps, o), d2 = distance(split, caps, o);
    EXPECT_NEAR(d1.distance, d2.distance, 1e-12) << "case " << c;
    if (d1.distance > 1e-9 || d1.collision) {
      EXPECT_EQ(collide(arm, caps, o), collide(split, caps, o)) << "case " << c;
    }
    hits += d1.collision;
  }
  EXPECT_GT(hits, cases(10000) / 5);
  EXPECT_LT(hits, cases(10000) * 4 / 5);
}

TEST(ArmMesh, PropertyU24RigidMotionInvariance) {
  std::mt19937_64 rng(24);
  for (int c = 0; c < cases(10000); ++c) {
    const Arm arm = random_arm(rng);
    TriangleMesh mesh = random_triangles_near(rng, arm, 2, 0.15);
    if (c % 4 == 0) append(mesh, make_sphere(random_backbone_point(rng, arm) + 0.2 * random_unit(rng), 0.1, 8, 4));
    const Frame g = random_frame(rng, 2.0);
    Arm moved = arm;
    moved.base = g * arm.base;
    TriangleMesh mm = mesh;
    transform(mm, g);
    const ExactObject o = prepare_object(mesh), om = prepare_object(mm);
    const CapModel caps = kBoth[c % 2];
    const ArmMeshDistance d = distance(arm, caps, o), dm = distance(moved, caps, om);
    EXPECT_NEAR(d.distance, dm.distance, 1e-13) << "case " << c;
    if (d.distance > 1e-9 || (d.collision && dm.collision)) {
      EXPECT_EQ(collide(arm, caps, o), collide(moved, caps, om)) << "case " << c;
    }
    if (d.distance > 1e-9) {
      EXPECT_NEAR((g * d.on_arm - dm.on_arm).norm(), 0, 1e-9) << "case " << c;
    }
  }
}

TEST(ArmMesh, PropertyFlatCollisionImpliesRoundCollision) {
  std::mt19937_64 rng(25);
  int flat_hits = 0, round_only = 0;
  for (int c = 0; c < cases(10000); ++c) {
    const Arm arm = random_arm(rng);
    const ExactObject o = prepare_object(random_triangles_near(rng, arm, 2, 0.15));
    const bool f = collide(arm, CapModel::flat, o), r = collide(arm, CapModel::round, o);
    if (f) {
      EXPECT_TRUE(r) << "case " << c;
    }
    EXPECT_GE(dist(arm, CapModel::flat, o), dist(arm, CapModel::round, o) - 1e-15) << "case " << c;
    flat_hits += f;
    round_only += r && !f;
  }
  EXPECT_GT(flat_hits, cases(10000) / 5);
  EXPECT_GT(round_only, 0);
}

// §5 "Independent cross-check": a triangular lattice on each face (covering radius ρ_g ≤ longest
// edge / N), exact point-to-solid distances at the samples, D_g their minimum:
// dist(M, S) ≤ D_g ≤ dist(M, S) + ρ_g. A sample inside the solid certifies a collision, D_g > ρ_g
// certifies freedom; cases in between are skipped.
TEST(ArmMesh, PropertyAgainstMeshSamplingOracle) {
  std::mt19937_64 rng(55);
  int certain_hit = 0, certain_free = 0, skipped = 0;
  const int n = cases(10000);
  for (int c = 0; c < n; ++c) {
    const Arm arm = random_arm(rng);
    const CapModel caps = kBoth[c % 2];
    const TriangleMesh mesh = random_triangles_near(rng, arm, 2, 0.12);
    const ExactObject o = prepare_object(mesh);
    const auto arcs = make_subarcs(arm, forward_kinematics(arm));
    double Dg = INFINITY, rho = 0;
    for (const auto& t : mesh.triangles) {
      const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], cc = mesh.vertices[t[2]];
      const double longest = std::max({(b - a).norm(), (cc - a).norm(), (cc - b).norm()});
      const int N = std::max(1, static_cast<int>(std::ceil(longest / 0.006)));
      rho = std::max(rho, longest / N);
      for (int i = 0; i <= N && Dg > 0; ++i)
        for (int j = 0; i + j <= N && Dg > 0; ++j) {
          const Vec3 p = a + (double(i) / N) * (b - a) + (double(j) / N) * (cc - a);
          Dg = std::min(Dg, signed_distance_point_arm(p, arcs, caps).signed_distance);
        }
    }
    const ArmMeshDistance d = distance(arm, caps, o);
    const bool hit = collide(arm, caps, o);
    EXPECT_EQ(hit, d.collision);
    if (Dg <= 0) {
      ++certain_hit;
      EXPECT_TRUE(hit) << "case " << c << " caps " << to_string(caps);
    } else if (Dg > rho) {
      ++certain_free;
      EXPECT_FALSE(hit) << "case " << c << " caps " << to_string(caps);
      EXPECT_LE(d.distance, Dg + 1e-13) << "case " << c;
      EXPECT_GE(d.distance, Dg - rho - 1e-13) << "case " << c;
    } else {
      ++skipped;
    }
  }
  EXPECT_GT(certain_hit, n / 5);
  EXPECT_GT(certain_free, n / 5);
  EXPECT_LT(skipped, n / 10);
}
