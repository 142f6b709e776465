// The tessellated arm: closed, outward, crack-free, vertices on the exact surface, the requested
// resolution, converging to the exact solid's volume.
#include <gtest/gtest.h>

#include <cmath>

#include "cdecom/distance/point_solid.h"
#include "cdecom/error.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/mesh/topology.h"
#include "cdecom/methods/arm_tessellation.h"

using namespace cdecom;

namespace {
const double kPi = std::acos(-1.0);

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

Arm octarm(double w1, double w2, double w3) {
  Arm a;
  a.sections = {{3.0, 0.35, 0.3, w1}, {-5.0, 0.3, 1.2, w2}, {8.0, 0.25, -2.0, w3}};
  return a;
}

// Flat-cap solid volume by Pappus: each section is a tube of cross-section πw² swept along s.
double flat_volume(const Arm& a) {
  double v = 0;
  for (const Section& s : a.sections) v += kPi * s.w * s.w * s.s;
  return v;
}
}  // namespace

TEST(ArmTessellation, FlatCapsGiveOneClosedOutwardSurface) {
  for (const Arm& arm : {octarm(0.04, 0.04, 0.04), octarm(0.045, 0.035, 0.025), octarm(0.025, 0.035, 0.045)}) {
    const TriangleMesh mesh = tessellate_arm(arm, CapModel::flat, 2000);
    const MeshTopology t = analyze_topology(mesh);
    EXPECT_TRUE(t.closed()) << t.boundary_edges << " boundary, " << t.misoriented_edges << " misoriented";
    EXPECT_EQ(t.distinct_vertices, mesh.vertices.size());  // no duplicated joint rings
    const double v = signed_volume(mesh), exact = flat_volume(arm);
    EXPECT_GT(v, 0.97 * exact);  // outward and inscribed: slightly below the exact volume
    EXPECT_LT(v, exact);
    // About 2,000 triangles per section (tube), plus caps and annuli.
    EXPECT_GT(mesh.triangles.size(), 3u * 1600);
    EXPECT_LT(mesh.triangles.size(), 3u * 2600);
  }
}

TEST(ArmTessellation, VerticesLieOnTheExactSurface) {
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    // Whole arm: no vertex outside the solid.
    const Arm arm = octarm(0.045, 0.035, 0.025);
    const TriangleMesh mesh = tessellate_arm(arm, caps, 1000);
    const std::vector<SubArc> arcs = make_subarcs(arm, forward_kinematics(arm));
    for (const Vec3& v : mesh.vertices) EXPECT_LE(signed_distance_point_arm(v, arcs, caps).signed_distance, 1e-12);
    // One section: every vertex on its boundary, except the two centres of the flat end discs.
    for (const Section& sec : arm.sections) {
      Arm one;
      one.sections = {sec};
      const TriangleMesh m1 = tessellate_arm(one, caps, 1000);
      const std::vector<SubArc> a1 = make_subarcs(one, forward_kinematics(one));
      int inside = 0;
      for (const Vec3& v : m1.vertices) {
        const double d = signed_distance_point_arm(v, a1, caps).signed_distance;
        EXPECT_LE(std::abs(d), 1e-12) << "depth " << -d;
        inside += d < -1e-12;
      }
      EXPECT_EQ(inside, 0);
    }
  }
}

TEST(ArmTessellation, RoundCapsAreClosedComponentsAndConverge) {
  const Arm arm = octarm(0.045, 0.035, 0.025);
  const TriangleMesh coarse = tessellate_arm(arm, CapModel::round, 250);
  const TriangleMesh fine = tessellate_arm(arm, CapModel::round, 8000);
  EXPECT_TRUE(analyze_topology(fine).closed());
  double exact = 0;  // per section: tube plus a full ball (two hemispheres)
  for (const Section& s : arm.sections) exact += kPi * s.w * s.w * s.s + 4.0 / 3.0 * kPi * s.w * s.w * s.w;
  const double ec = std::abs(signed_volume(coarse) - exact), ef = std::abs(signed_volume(fine) - exact);
  EXPECT_LT(ef, ec / 10);  // second order in the resolution: 32× the triangles, ≥ 10× less error
  EXPECT_LT(ef, 0.01 * exact);
}

TEST(ArmTessellation, StraightAndTinyCurvatureSections) {
  Arm arm;
  arm.sections = {{0.0, 0.5, 0.0, 0.05}, {1e-12, 0.5, 0.7, 0.05}};
  const TriangleMesh mesh = tessellate_arm(arm, CapModel::flat, 500);
  EXPECT_TRUE(analyze_topology(mesh).closed());
  EXPECT_NEAR(bounding_box(mesh).max().z(), 1.0, 1e-12);
}

TEST(ArmTessellation, BadParametersAreErrors) {
  EXPECT_THROW(tessellate_arm(octarm(0.045, 0.035, 0.025), CapModel::flat, 10), InputError);
  Arm bad = octarm(0.045, 0.035, 0.025);
  bad.sections[1].s = -1;
  EXPECT_THROW(tessellate_arm(bad, CapModel::flat, 2000), InputError);
  bad = octarm(0.045, 0.035, 0.025);
  bad.sections[2].kappa = 50;  // |κ|w = 1.25 with flat caps
  EXPECT_THROW(tessellate_arm(bad, CapModel::flat, 2000), InputError);
}
