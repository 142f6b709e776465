// The FCL baselines (fcl-mesh:N, fcl-capsules:K) against the exact method: the same answers on
// clear cases, errors within the bounds of baselines/README.md, convergence at the expected rate,
// the surfaces-only limitation, and bad resolutions as InputError.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/methods/method.h"

using namespace cdecom;

namespace {
const double kPi = std::acos(-1.0);

Arm octarm() {
  Arm a;
  a.sections = {{3.0, 0.35, 0.3, 0.045}, {-5.0, 0.3, 1.2, 0.035}, {8.0, 0.25, -2.0, 0.025}};
  return a;
}

// (1 − cos(|κ|L/2))/|κ|: the sagitta of an arc of length L, written to stay exact at κ → 0.
double sagitta(double kappa, double L) {
  const double k = std::abs(kappa);
  return k == 0 ? 0.0 : 2.0 * std::pow(std::sin(k * L / 4.0), 2) / k;
}

// Bounds of README "fcl-mesh": the mesh lies between e_out outside and e_in inside the exact
// surface, so d_exact − e_out ≤ d_mesh ≤ d_exact + e_in while both are separated.
struct MeshBound {
  double e_in = 0, e_out = 0;
};
MeshBound mesh_bound(const Arm& arm, CapModel caps, int n) {
  // A method given no arm description fixes its layout from the first configuration: this one.
  const TessellationLayout l = tessellation_layout(arm, caps, n);
  const int m = l.segments, bands = l.cap_bands;
  MeshBound b;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& s = arm.sections[i];
    const int rings = l.rings[i];
    const double around = s.w * (1 - std::cos(kPi / m)), along = sagitta(s.kappa, s.s / rings);
    const double cap = caps == CapModel::round ? s.w * (1 - std::cos(kPi / (4 * bands))) : 0.0;
    b.e_in = std::max(b.e_in, around + (1 + std::abs(s.kappa) * s.w) * along + cap);
    b.e_out = std::max(b.e_out, (1 - std::abs(s.kappa) * s.w) * along);
  }
  return b;
}

// Bounds of README "fcl-capsules": chord sagitta h per section, and the round ends against flat caps.
double capsule_sagitta(const Arm& arm, int k) {
  double h = 0;
  for (const Section& s : arm.sections) h = std::max(h, sagitta(s.kappa, s.s / k));
  return h;
}
double max_radius(const Arm& arm) {
  double w = 0;
  for (const Section& s : arm.sections) w = std::max(w, s.w);
  return w;
}

// FCL's capsule distances come from libccd's GJK, which stops once a step gains less than
// DistanceRequest::distance_tolerance = 1e-6 m: observed up to 1.1e-6 m too large.
const double kGjk = 3e-6;

// A 1 mm box centred at p: a nearly point-like object, closed.
TriangleMesh speck(const Vec3& p) { return make_box(p - Vec3::Constant(5e-4), p + Vec3::Constant(5e-4)); }

struct Answer {
  bool collision;
  double distance;
};
Answer ask(Method& m, const TriangleMesh& object, const Arm& arm) {
  m.prepare(object);
  m.set_configuration(arm);
  const bool c = m.collide();
  return {c, *m.distance()};
}

std::string error_of(const std::string& spec) {
  try {
    make_method(spec, CapModel::flat);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Points near the arm: a random backbone point pushed out along a random normal to `gap` beyond
// its tube (seeded, the same for every resolution).
std::vector<Vec3> points_near(const Arm& arm, int count, double gap_lo, double gap_hi) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const ArmFrames f = forward_kinematics(arm);
  std::vector<Vec3> out;
  for (int c = 0; c < count; ++c) {
    const std::size_t i = static_cast<std::size_t>(u(rng) * arm.sections.size()) % arm.sections.size();
    const Section& s = arm.sections[i];
    const Frame G = f.start[i] * arc_transform(s.kappa, (0.1 + 0.8 * u(rng)) * s.s);
    const double a = 2 * kPi * u(rng), r = s.w + gap_lo + (gap_hi - gap_lo) * u(rng);
    out.push_back(G.translation() + r * (std::cos(a) * G.linear().col(0) + std::sin(a) * G.linear().col(1)));
  }
  return out;
}
}  // namespace

TEST(FclMethods, NamesAndFactory) {
  EXPECT_EQ(make_method("fcl-mesh:2000", CapModel::flat)->name(), "fcl-mesh:2000");
  EXPECT_EQ(make_method("fcl-capsules:16", CapModel::round)->name(), "fcl-capsules:16");
  const std::string unknown = error_of("fcl-nonsense:3");
  EXPECT_NE(unknown.find("fcl-mesh:N"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("fcl-capsules:K"), std::string::npos) << unknown;
}

TEST(FclMethods, BadResolutionsAreInputErrors) {
  EXPECT_NE(error_of("fcl-mesh").find("fcl-mesh:2000"), std::string::npos) << error_of("fcl-mesh");
  EXPECT_NE(error_of("fcl-mesh:23").find("at least 24"), std::string::npos) << error_of("fcl-mesh:23");
  EXPECT_NE(error_of("fcl-capsules").find("capsules per section"), std::string::npos) << error_of("fcl-capsules");
  EXPECT_NE(error_of("fcl-capsules:0").find("positive integer"), std::string::npos) << error_of("fcl-capsules:0");
  EXPECT_NE(error_of("fcl-mesh:abc").find("positive integer"), std::string::npos) << error_of("fcl-mesh:abc");
  EXPECT_EQ(error_of("fcl-mesh:24"), "(no error)");
  EXPECT_EQ(error_of("fcl-capsules:1"), "(no error)");
}

TEST(FclMethods, InvalidArmIsInputError) {
  Arm bad = octarm();
  bad.sections[2].kappa = 50;  // |κ|w = 1.25: no flat-cap solid
  for (const char* spec : {"fcl-mesh:500", "fcl-capsules:8"}) {
    auto m = make_method(spec, CapModel::flat);
    m->prepare(make_box(Vec3(-2, -2, 0.1), Vec3(2, 2, 0.2)));  // a slab across the arm
    m->set_configuration(octarm());
    EXPECT_TRUE(m->collide()) << spec;
    EXPECT_THROW(m->set_configuration(bad), InputError) << spec;
    EXPECT_FALSE(m->collide()) << spec << ": no answer left over from the last configuration";
  }
}

// Objects well clear of the arm: no collision, distances within the derived bounds of exact's.
TEST(FclMethods, AgreeWithExactWhenFarApart) {
  const Arm arm = octarm();
  const std::vector<Vec3> centres = {{0.45, 0.1, 0.3}, {-0.3, 0.25, 0.6}, {0.0, 0.0, -0.25}, {0.1, -0.4, 0.9}};
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    auto exact = make_method("exact", caps);
    for (const Vec3& c : centres) {
      const TriangleMesh object = make_sphere_with_triangles(c, 0.1, 400);
      const Answer e = ask(*exact, object, arm);
      ASSERT_FALSE(e.collision);
      ASSERT_GT(e.distance, 0.02);
      for (const int n : {500, 2000}) {
        auto m = make_method("fcl-mesh:" + std::to_string(n), caps);
        const Answer a = ask(*m, object, arm);
        const MeshBound b = mesh_bound(arm, caps, n);
        EXPECT_FALSE(a.collision) << m->name();
        EXPECT_GE(a.distance, e.distance - b.e_out - 1e-9) << m->name();
        EXPECT_LE(a.distance, e.distance + b.e_in + 1e-9) << m->name();
      }
      for (const int k : {4, 16}) {
        auto m = make_method("fcl-capsules:" + std::to_string(k), caps);
        const Answer a = ask(*m, object, arm);
        const double h = capsule_sagitta(arm, k), tip = caps == CapModel::flat ? max_radius(arm) : 0.0;
        EXPECT_FALSE(a.collision) << m->name();
        EXPECT_GE(a.distance, e.distance - h - tip - kGjk) << m->name();
        EXPECT_LE(a.distance, e.distance + h + kGjk) << m->name();
      }
    }
  }
}

TEST(FclMethods, AgreeWithExactOnDeepOverlap) {
  const Arm arm = octarm();
  const ArmFrames f = forward_kinematics(arm);
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    for (std::size_t i = 0; i < arm.sections.size(); ++i) {
      // A ball of radius 2w around mid-section i: the surfaces cross all round.
      const Section& s = arm.sections[i];
      const Vec3 mid = backbone_point(f.start[i], s.kappa, 0.5 * s.s);
      const TriangleMesh object = make_sphere_with_triangles(mid, 2 * s.w, 400);
      for (const char* spec : {"exact", "fcl-mesh:500", "fcl-mesh:2000", "fcl-capsules:4", "fcl-capsules:16"}) {
        auto m = make_method(spec, caps);
        const Answer a = ask(*m, object, arm);
        EXPECT_TRUE(a.collision) << spec << " section " << i;
        EXPECT_EQ(a.distance, 0.0) << spec << " section " << i;
      }
    }
  }
}

// Straight tube: the inscribed polygon is the only error, w(1 − cos(π/m)), attained at the middle of
// a polygon edge; sampled densely around, the largest error must match it and fall like 1/N.
TEST(FclMethods, MeshErrorOnStraightTubeMatchesFormulaAndFallsLikeOneOverN) {
  Arm arm;
  arm.sections = {{0.0, 0.4, 0.0, 0.04}};
  auto exact = make_method("exact", CapModel::flat);
  exact->set_configuration(arm);
  std::vector<double> worst;
  for (const int n : {500, 2000, 8000}) {
    auto m = make_method("fcl-mesh:" + std::to_string(n), CapModel::flat);
    m->set_configuration(arm);
    double e = 0;
    for (int j = 0; j < 2880; ++j) {  // 1/16° apart: the worst angle is met to within 4 % of its error
      const double a = 2 * kPi * j / 2880;
      const TriangleMesh object = speck(Vec3(0.0605 * std::cos(a), 0.0605 * std::sin(a), 0.2));
      exact->prepare(object);
      m->prepare(object);
      const double d = *m->distance() - *exact->distance();
      EXPECT_GE(d, -1e-12) << "inscribed: never closer than exact";
      e = std::max(e, d);
    }
    const int segments = tessellation_layout(arm, CapModel::flat, n).segments;
    const double formula = arm.sections[0].w * (1 - std::cos(kPi / segments));
    EXPECT_GT(e, 0.95 * formula) << "N " << n;
    EXPECT_LT(e, 1.001 * formula + 1e-12) << "N " << n;
    worst.push_back(e);
  }
  // m ∝ √N, so 4× the triangles ≈ 4× less error (rounding of m moves it a little).
  for (std::size_t i = 1; i < worst.size(); ++i) {
    EXPECT_GT(worst[i - 1] / worst[i], 3.0);
    EXPECT_LT(worst[i - 1] / worst[i], 5.5);
  }
}

// The OctArm with random objects nearby: the mean error shrinks like 1/N, and every error stays in
// the bound.
TEST(FclMethods, MeshDistanceConvergesOnOctArm) {
  const Arm arm = octarm();
  const std::vector<Vec3> points = points_near(arm, 48, 0.01, 0.05);
  auto exact = make_method("exact", CapModel::flat);
  std::vector<double> exact_d;
  for (const Vec3& p : points) exact_d.push_back(ask(*exact, speck(p), arm).distance);
  std::vector<double> mean;
  for (const int n : {500, 2000, 8000}) {
    auto m = make_method("fcl-mesh:" + std::to_string(n), CapModel::flat);
    m->set_configuration(arm);
    const MeshBound b = mesh_bound(arm, CapModel::flat, n);
    double sum = 0;
    for (std::size_t j = 0; j < points.size(); ++j) {
      m->prepare(speck(points[j]));
      const double d = *m->distance() - exact_d[j];
      EXPECT_GE(d, -b.e_out - 1e-9) << "N " << n << " point " << j;
      EXPECT_LE(d, b.e_in + 1e-9) << "N " << n << " point " << j;
      sum += std::abs(d);
    }
    mean.push_back(sum / points.size());
  }
  for (std::size_t i = 1; i < mean.size(); ++i) {
    EXPECT_GT(mean[i - 1] / mean[i], 2.5) << mean[i - 1] << " -> " << mean[i];
    EXPECT_LT(mean[i - 1] / mean[i], 6.5) << mean[i - 1] << " -> " << mean[i];
  }
}

// One bent section, round caps (no tip effect): objects swept along the outside of the bend see
// the capsule chain too far by at most the sagitta h(K), inside too near by at most h(K); both
// extremes are reached at chord midpoints, and h(K) falls like 1/K².
TEST(FclMethods, CapsuleErrorIsTheChordSagittaAndFallsLikeOneOverKSquared) {
  Arm arm;
  arm.sections = {{5.0, 0.4, 0.0, 0.03}};
  const ArmFrames f = forward_kinematics(arm);
  auto exact = make_method("exact", CapModel::round);
  exact->set_configuration(arm);
  std::vector<double> outside_worst;
  for (const int k : {4, 8, 16}) {
    auto m = make_method("fcl-capsules:" + std::to_string(k), CapModel::round);
    m->set_configuration(arm);
    const double h = capsule_sagitta(arm, k);
    double outside = 0, inside = 0;
    for (int j = 0; j <= 200; ++j) {
      const Frame G = f.start[0] * arc_transform(5.0, (0.05 + 0.9 * j / 200.0) * 0.4);
      for (const double side : {1.0, -1.0}) {  // x: the outside of the bend for κ > 0
        const TriangleMesh object = speck(G.translation() + side * 0.0505 * G.linear().col(0));
        exact->prepare(object);
        m->prepare(object);
        const double d = *m->distance() - *exact->distance();
        (side > 0 ? outside : inside) = side > 0 ? std::max(outside, d) : std::min(inside, d);
        EXPECT_LE(std::abs(d), h + kGjk) << "K " << k;
      }
    }
    EXPECT_GT(outside, 0.9 * h) << "K " << k;
    EXPECT_LT(inside, -0.9 * h) << "K " << k;
    outside_worst.push_back(outside);
  }
  for (std::size_t i = 1; i < outside_worst.size(); ++i) {
    EXPECT_GT(outside_worst[i - 1] / outside_worst[i], 3.5);
    EXPECT_LT(outside_worst[i - 1] / outside_worst[i], 4.5);
  }
}

// Flat caps (the default solid): the round capsule end overshoots the flat tip disc by w.
TEST(FclMethods, CapsuleOvershootsFlatTipByW) {
  Arm arm;
  arm.sections = {{0.0, 0.4, 0.0, 0.03}};
  const TriangleMesh object = speck(Vec3(0, 0, 0.4 + 0.05 + 5e-4));  // 5 cm beyond the tip disc
  const Answer e = ask(*make_method("exact", CapModel::flat), object, arm);
  auto capsules = make_method("fcl-capsules:4", CapModel::flat);
  const Answer c = ask(*capsules, object, arm);
  EXPECT_NEAR(e.distance, 0.05, 1e-9);
  EXPECT_NEAR(c.distance, 0.05 - 0.03, kGjk);
  // A speck 2 cm beyond the tip: clear of the exact solid, inside the capsule's end.
  const TriangleMesh close = speck(Vec3(0, 0, 0.4 + 0.02));
  EXPECT_FALSE(ask(*make_method("exact", CapModel::flat), close, arm).collision);
  EXPECT_TRUE(ask(*capsules, close, arm).collision);
}

TEST(FclMethods, BytesCountWhatIsStored) {
  const Arm arm = octarm();
  const TriangleMesh object = make_sphere_with_triangles(Vec3(0.5, 0, 0.5), 0.1, 400);
  auto small = make_method("fcl-mesh:2000", CapModel::flat), large = make_method("fcl-mesh:8000", CapModel::flat);
  small->prepare(object);
  large->prepare(object);
  small->set_configuration(arm);
  large->set_configuration(arm);
  // At least vertices and triangles; the tree about doubles that. About 4× for 4× the triangles.
  const TriangleMesh t = tessellate_arm(arm, CapModel::flat, 2000);
  EXPECT_GT(small->model_bytes(), t.bytes());
  EXPECT_GT(static_cast<double>(large->model_bytes()) / small->model_bytes(), 3.5);
  EXPECT_LT(static_cast<double>(large->model_bytes()) / small->model_bytes(), 4.5);
  EXPECT_EQ(small->object_bytes(), large->object_bytes());
  EXPECT_GT(small->object_bytes(), object.bytes());
  auto c8 = make_method("fcl-capsules:8", CapModel::flat), c32 = make_method("fcl-capsules:32", CapModel::flat);
  c8->prepare(object);
  c32->prepare(object);
  c8->set_configuration(arm);
  c32->set_configuration(arm);
  EXPECT_EQ(c32->model_bytes(), 4 * c8->model_bytes());  // 3 sections × K capsules, each a shape and a pose
  EXPECT_GT(c8->model_bytes(), 0u);
  EXPECT_EQ(c8->object_bytes(), small->object_bytes());
}
