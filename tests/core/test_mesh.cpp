// Procedural objects are closed with outward orientation; topology detects every kind of defect.
#include <gtest/gtest.h>

#include <cmath>

#include "cdecom/error.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/mesh/topology.h"

using namespace cdecom;

namespace {
// Signed volume by the divergence theorem: positive for outward-oriented closed meshes.
double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}
const double kPi = std::acos(-1.0);
}  // namespace

TEST(Procedural, BoxIsClosedOutwardWithExactVolume) {
  const TriangleMesh box = make_box(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_TRUE(analyze_topology(box).closed());
  EXPECT_NEAR(signed_volume(box), 2 * 4 * 6, 1e-12);
}

TEST(Procedural, SphereIsClosedInscribedAndConverges) {
  const TriangleMesh s = make_sphere(Vec3(1, 2, 3), 0.5, 16, 8);
  EXPECT_EQ(s.triangles.size(), 2u * 16 * 7);
  EXPECT_TRUE(analyze_topology(s).closed());
  for (const Vec3& v : s.vertices) EXPECT_NEAR((v - Vec3(1, 2, 3)).norm(), 0.5, 1e-15);
  const double exact = 4.0 / 3.0 * kPi * 0.125;
  const double coarse = signed_volume(s), fine = signed_volume(make_sphere(Vec3(1, 2, 3), 0.5, 128, 64));
  EXPECT_GT(coarse, 0);
  EXPECT_LT(coarse, fine);
  EXPECT_LT(fine, exact);
  EXPECT_NEAR(fine, exact, 2e-3 * exact);
  const TriangleMesh n = make_sphere_with_triangles(Vec3::Zero(), 1, 10000);
  EXPECT_NEAR(static_cast<double>(n.triangles.size()), 10000, 600);
  EXPECT_TRUE(analyze_topology(n).closed());
}

TEST(Procedural, CylinderAndClutterAreClosed) {
  const TriangleMesh c = make_cylinder(Vec3(0, 0, 1), 0.2, 0.5, 32);
  EXPECT_EQ(c.triangles.size(), 4u * 32);
  EXPECT_TRUE(analyze_topology(c).closed());
  EXPECT_GT(signed_volume(c), 0);
  const TriangleMesh clutter = make_box_clutter(Vec3(-1, -1, 0), Vec3(1, 1, 1), 10, 42);
  EXPECT_EQ(clutter.triangles.size(), 120u);
  EXPECT_TRUE(analyze_topology(clutter).closed());
  // Reproducible from the seed, different for another seed.
  EXPECT_EQ(make_box_clutter(Vec3(-1, -1, 0), Vec3(1, 1, 1), 10, 42).vertices, clutter.vertices);
  EXPECT_NE(make_box_clutter(Vec3(-1, -1, 0), Vec3(1, 1, 1), 10, 43).vertices, clutter.vertices);
}

TEST(Procedural, BadParametersAreErrors) {
  EXPECT_THROW(make_box(Vec3(1, 0, 0), Vec3(0, 1, 1)), InputError);
  EXPECT_THROW(make_sphere(Vec3::Zero(), -1, 8, 4), InputError);
  EXPECT_THROW(make_sphere(Vec3::Zero(), 1, 2, 4), InputError);
  EXPECT_THROW(make_cylinder(Vec3::Zero(), 1, 0, 8), InputError);
  EXPECT_THROW(make_box_clutter(Vec3::Zero(), Vec3::Ones(), 0, 1), InputError);
}

TEST(Topology, DetectsBoundaryNonManifoldAndMisorientedEdges) {
  TriangleMesh box = make_box(Vec3::Zero(), Vec3::Ones());
  TriangleMesh open = box;
  open.triangles.pop_back();
  MeshTopology t = analyze_topology(open);
  EXPECT_FALSE(t.closed());
  EXPECT_EQ(t.boundary_edges, 3u);

  TriangleMesh flipped = box;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  t = analyze_topology(flipped);
  EXPECT_FALSE(t.closed());
  EXPECT_EQ(t.misoriented_edges, 3u);

  TriangleMesh fin = box;  // a third face on an existing edge
  fin.vertices.push_back(Vec3(0.5, -1, 0));
  fin.triangles.push_back({0, 1, 8});
  t = analyze_topology(fin);
  EXPECT_EQ(t.non_manifold_edges, 1u);
  EXPECT_FALSE(t.closed());

  // Duplicated vertices (as STL gives) are welded by position: still closed.
  TriangleMesh soup;
  for (const auto& tri : box.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(box.vertices[tri[k]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  t = analyze_topology(soup);
  EXPECT_TRUE(t.closed());
  EXPECT_EQ(t.distinct_vertices, 8u);
  EXPECT_FALSE(analyze_topology(TriangleMesh{}).closed());
}
