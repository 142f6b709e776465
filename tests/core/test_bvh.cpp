// The object tree and arm bounds (design note §4.5), point-in-closed-mesh (§5), and the central
// property: BVH traversal with pruning gives the brute-force answers (bool exactly, distance to
// 1e-12).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "cdecom/bvh/arm_bounds.h"
#include "cdecom/bvh/object_bvh.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/distance/point_solid.h"
#include "cdecom/distance/point_triangle.h"
#include "cdecom/distance/segment_triangle.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/query/arm_mesh.h"
#include "cdecom/query/point_in_mesh.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

namespace {

bool box_contains(const Vec3& lo, const Vec3& hi, const Vec3& p) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

// A random object near the arm: a soup of triangles, or a closed sphere or box clutter.
TriangleMesh random_object(std::mt19937_64& rng, const Arm& arm, int kind) {
  std::uniform_real_distribution<double> u(0, 1);
  if (kind == 3) {  // a closed sphere swallowing the whole arm: only containment can find it
    double reach = 0;
    for (const Section& sec : arm.sections) reach += sec.s + sec.w;
    return make_sphere(arm.base.translation() + 0.3 * u(rng) * random_unit(rng), reach + 0.4, 10, 5);
  }
  if (kind == 0) return random_triangles_near(rng, arm, 3 + static_cast<int>(u(rng) * 10), 0.15);
  if (kind == 1)
    return make_sphere(random_backbone_point(rng, arm) + (0.1 + 0.5 * u(rng)) * random_unit(rng), 0.05 + 0.2 * u(rng), 8, 4);
  const Vec3 c = random_backbone_point(rng, arm) + (0.1 + 0.4 * u(rng)) * random_unit(rng);
  return make_box_clutter(c - Vec3::Constant(0.2), c + Vec3::Constant(0.2), 4, static_cast<std::uint64_t>(u(rng) * 1e9));
}

}  // namespace

TEST(ObjectBVH, StructureCoversEveryTriangleOnceWithNestedBoxes) {
  for (int tris : {12, 100, 1024, 5000}) {
    const TriangleMesh m = make_sphere_with_triangles(Vec3(0.1, -0.2, 0.3), 0.7, tris);
    const ObjectBVH bvh(m);
    const auto& nodes = bvh.nodes();
    std::vector<int> seen(m.triangles.size(), 0);
    std::size_t leaves = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const auto& nd = nodes[i];
      if (nd.leaf()) {
        ++leaves;
        EXPECT_LE(nd.count, 8);
        for (int k = nd.first; k < nd.first + nd.count; ++k) {
          ++seen[static_cast<std::size_t>(bvh.original_index(static_cast<std::size_t>(k)))];
          const auto& t = m.triangles[static_cast<std::size_t>(bvh.original_index(static_cast<std::size_t>(k)))];
          for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(bvh.corners(static_cast<std::size_t>(k))[c], m.vertices[static_cast<std::size_t>(t[c])]);
            EXPECT_TRUE(box_contains(nd.lo, nd.hi, m.vertices[static_cast<std::size_t>(t[c])]));
          }
        }
      } else {
        for (int c = nd.first; c <= nd.first + 1; ++c) {
          EXPECT_GT(c, static_cast<int>(i));
          EXPECT_TRUE(box_contains(nd.lo, nd.hi, nodes[c].lo) && box_contains(nd.lo, nd.hi, nodes[c].hi));
        }
      }
    }
    for (int s : seen) EXPECT_EQ(s, 1);
    EXPECT_EQ(nodes.size(), 2 * leaves - 1);
    // A sphere's triangles are spread evenly: the area splits stay within a few levels of balance.
    EXPECT_LE(bvh.depth(), static_cast<int>(std::ceil(std::log2(m.triangles.size()))) + 3);
    EXPECT_GT(bvh.bytes(), m.triangles.size() * 3 * sizeof(Vec3));
    // Corners (72 bytes), culling axes (96), nodes and indices: about 200 bytes per triangle.
    EXPECT_LT(bvh.bytes(), m.triangles.size() * 300);
    // The axes of each slot: unit normal, edge axes unit, in the plane, across their edge and
    // pointing away from the opposite corner (so the triangle lies on their inner side).
    for (std::size_t k = 0; k < bvh.triangle_count(); ++k) {
      const Vec3* v = bvh.corners(k);
      const TriangleAxes& ax = bvh.axes(k);
      if (((v[1] - v[0]).cross(v[2] - v[0])).norm() == 0) continue;
      EXPECT_NEAR(ax.normal.norm(), 1, 1e-15);
      for (int e = 0; e < 3; ++e) {
        const Vec3& mo = ax.edge_out[e];
        const Vec3 edge = v[(e + 1) % 3] - v[e];
        EXPECT_NEAR(mo.norm(), 1, 1e-15);
        EXPECT_NEAR(mo.dot(ax.normal), 0, 1e-15);
        EXPECT_NEAR(mo.dot(edge), 0, 1e-15 * edge.norm());
        EXPECT_LT(mo.dot(v[(e + 2) % 3] - v[e]), 0);
      }
    }
  }
  EXPECT_TRUE(ObjectBVH(TriangleMesh{}).empty());
}

// Surface-area splits can peel a few triangles at a time; below depth 32 the build falls back to
// median splits, so the traversals' fixed stacks (128 entries) always suffice.
TEST(ObjectBVH, DepthStaysBoundedWhereSurfaceAreaSplitsUnbalance) {
  const auto tiny_triangle = [](TriangleMesh& m, const Vec3& p, double size) {
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.push_back(p);
    m.vertices.push_back(p + Vec3(size, 0, 0));
    m.vertices.push_back(p + Vec3(0, size, 0));
    m.triangles.push_back({base, base + 1, base + 2});
  };
  // Triangles at x = 2^k: every area split takes the far one alone.
  TriangleMesh spread;
  for (int k = 0; k < 600; ++k) tiny_triangle(spread, Vec3(std::ldexp(1.0, k % 300) * (k < 300 ? 1 : -1), 0, 0), 1e-3);
  // One triangle repeated: every centroid in one bin, so only median splits.
  TriangleMesh same;
  for (int k = 0; k < 1000; ++k) tiny_triangle(same, Vec3(0.5, 0.25, 0), 0.1);
  for (const TriangleMesh* m : {&spread, &same}) {
    const ObjectBVH bvh(*m);
    const int log_n = static_cast<int>(std::ceil(std::log2(m->triangles.size())));
    EXPECT_LE(bvh.depth(), 32 + log_n + 1);
    std::vector<int> seen(m->triangles.size(), 0);
    for (const auto& nd : bvh.nodes())
      if (nd.leaf())
        for (int k = nd.first; k < nd.first + nd.count; ++k) ++seen[static_cast<std::size_t>(bvh.original_index(static_cast<std::size_t>(k)))];
    for (int s : seen) EXPECT_EQ(s, 1);
  }
  EXPECT_GT(ObjectBVH(spread).depth(), 32);  // the area splits did unbalance it: the bound was needed
  EXPECT_LE(ObjectBVH(same).depth(), static_cast<int>(std::ceil(std::log2(1000))) + 1);
}

TEST(ArmBounds, TubeBoxIsTightAndSpheresEnclosePieces) {
  // §4.5: the backbone AABB contains every sampled point and is touched by the samples up to the
  // sampling sagitta; sub-arc and piece spheres contain their arcs.
  std::mt19937_64 rng(41);
  for (int c = 0; c < cases(2000); ++c) {
    const Arm arm = random_arm(rng, 1);
    const Section& sec = arm.sections[0];
    const Frame F = forward_kinematics(arm).start[0];
    const Eigen::AlignedBox3d box = section_backbone_box(F, sec);
    const int n = 2000;
    Eigen::AlignedBox3d sampled;
    for (int k = 0; k <= n; ++k) sampled.extend(backbone_point(F, sec.kappa, k * sec.s / n));
    const double h = sec.s / n, slack = 1e-14 * (1 + F.translation().norm() + sec.s);
    EXPECT_TRUE((sampled.min().array() >= box.min().array() - slack).all()) << c;
    EXPECT_TRUE((sampled.max().array() <= box.max().array() + slack).all()) << c;
    const double sag = std::abs(sec.kappa) * h * h / 2 + slack;
    EXPECT_TRUE((sampled.min().array() <= box.min().array() + sag).all()) << c;
    EXPECT_TRUE((sampled.max().array() >= box.max().array() - sag).all()) << c;
    // The sub-arcs' boxes (no trigonometry) add up to the section's, to rounding.
    Eigen::AlignedBox3d from_arcs;
    for (const SubArc& a : make_subarcs(arm, forward_kinematics(arm))) from_arcs.extend(subarc_backbone_box(a));
    EXPECT_LE((from_arcs.min() - box.min()).cwiseAbs().maxCoeff(), slack) << c;
    EXPECT_LE((from_arcs.max() - box.max()).cwiseAbs().maxCoeff(), slack) << c;
    for (const SubArc& a : make_subarcs(arm, forward_kinematics(arm))) {
      Sphere pieces[4];
      subarc_piece_spheres(a, 4, pieces);
      const Sphere whole = subarc_sphere(a);
      for (int k = 0; k <= 400; ++k) {
        const double sigma = k * a.len / 400;
        const Vec3 p = backbone_point(a.f0, a.kappa, sigma);
        EXPECT_LE((p - whole.centre).norm(), whole.radius + slack);
        const Sphere& s = pieces[std::min(3, static_cast<int>(4 * sigma / a.len))];
        EXPECT_LE((p - s.centre).norm(), s.radius + slack);
      }
    }
  }
}

// prepare_arm's culling bounds hold their pieces with no tolerance: every sampled backbone point of
// piece k lies in its sphere and in its chord capsule (bends up to a quarter turn per sub-arc, arms
// 50 m off the origin too; the samples' own rounding is far below the radii's slack).
TEST(ArmBounds, PreparedPieceSpheresAndCapsulesHoldTheirPieces) {
  std::mt19937_64 rng(43);
  constexpr int P = PreparedArm::kPiecesPerArc;
  for (int c = 0; c < cases(400); ++c) {
    Arm arm = random_arm(rng, 3);
    if (c % 5 == 0) arm.base.translation() += 50 * random_unit(rng);
    const PreparedArm prepared = prepare_arm(arm, CapModel::round);
    ASSERT_EQ(prepared.pieces.size(), prepared.arcs.size());
    for (std::size_t a = 0; a < prepared.arcs.size(); ++a) {
      const SubArc& arc = prepared.arcs[a];
      for (int k = 0; k < P; ++k) {
        const PreparedArm::PieceSpheres& ps = prepared.pieces[a];
        const Vec3 centre(ps.x[k], ps.y[k], ps.z[k]);
        const Capsule& cap = prepared.capsules[a * P + static_cast<std::size_t>(k)];
        for (int i = 0; i <= 20; ++i) {
          const Vec3 p = backbone_point(arc.f0, arc.kappa, (k + i / 20.0) * arc.len / P);
          EXPECT_LE((p - centre).norm(), ps.r[k]) << c << " arc " << a << " piece " << k;
          EXPECT_LE(distance_point_segment(p, cap.a, cap.b), cap.radius) << c << " arc " << a << " piece " << k;
        }
      }
    }
  }
}

// The sub-arcs of a one-section arm across the bend range: straight, tiny (1e-9), quarter-turn
// and moderate bends, every 7th case far off (50 m: absolute slacks must hold there too).
std::vector<SubArc> bend_range_subarcs(std::mt19937_64& rng, int c) {
  std::uniform_real_distribution<double> u(0, 1);
  const double half_pi = 2 * std::atan(1.0);
  Arm arm;
  arm.base.translation() = (c % 7 == 0 ? 50.0 : 1.0) * random_unit(rng);
  const double len = 0.01 + 0.6 * u(rng), pick = u(rng);
  const double kappa = pick < 0.1 ? 0.0 : pick < 0.2 ? (u(rng) - 0.5) * 1e-9
                                    : pick < 0.3 ? half_pi / len : (2 * u(rng) - 1) * half_pi / len;
  arm.sections = {{kappa, len, 2 * half_pi * (2 * u(rng) - 1), 0.03}};
  return make_subarcs(arm, forward_kinematics(arm));
}

TEST(ArmBounds, SubArcCapsuleHoldsTheArcWithTheTrigonometricSagitta) {
  // subarc_capsule's radius (from the control points, no trigonometry) holds every sampled point of
  // the sub-arc and equals the sagitta (1 − cos(θℓ/2))/|κ| of the one-piece capsule up to the slacks,
  // for straight, tiny, moderate and quarter-turn bends (a far-off arm: the slack is absolute).
  std::mt19937_64 rng(47);
  for (int c = 0; c < cases(3000); ++c) {
    for (const SubArc& a : bend_range_subarcs(rng, c)) {
      const Capsule cap = subarc_capsule(a);
      Capsule one;
      subarc_piece_capsules(a, 1, &one);
      const double scale = a.B0.cwiseAbs().maxCoeff() + a.len;
      EXPECT_LE((cap.a - a.B0).norm() + (cap.b - a.B2).norm(), 0) << c;
      EXPECT_NEAR(cap.radius, one.radius, 2e-12 * scale) << "case " << c << " kappa " << a.kappa;  // both slacks
      for (int k = 0; k <= 200; ++k) {
        const Vec3 p = backbone_point(a.f0, a.kappa, k * a.len / 200);
        EXPECT_LE(distance_point_segment(p, cap.a, cap.b), cap.radius) << "case " << c << " k " << k;
      }
    }
  }
}

// The support max n·(x − o) of a quarter circle, analytically: toward the middle of the arc it is
// attained there (interior), away from it at both ends, against the start tangent at the start,
// along the binormal everywhere, tilted off the plane at the in-plane direction's maximum.
TEST(ArmBounds, SupportOfAQuarterCircleAnalytic) {
  const double R = 0.4, half_pi = 2 * std::atan(1.0);
  Frame F = Frame::Identity();  // start (R, 0, 0), outward +x, tangent +z: the arc about the origin
  F.linear().col(0) = Vec3(1, 0, 0), F.linear().col(1) = Vec3(0, -1, 0), F.linear().col(2) = Vec3(0, 0, 1);
  F.translation() = Vec3(R, 0, 0);
  const SubArc a = make_subarc(F, 1 / R, R * half_pi, 0);  // to (0, 0, R)
  const Vec3 o(0.1, -0.2, 0.3), mid = Vec3(1, 0, 1).normalized();
  EXPECT_NEAR(subarc_support(a, mid, o), R - mid.dot(o), 1e-15);
  EXPECT_NEAR(subarc_support(a, -mid, o), -R * std::sqrt(0.5) + mid.dot(o), 1e-15);
  EXPECT_NEAR(subarc_support(a, Vec3(0, 0, -1), o), o.z(), 1e-15);
  EXPECT_NEAR(subarc_support(a, Vec3(0, 1, 0), o), -o.y(), 1e-15);
  const Vec3 tilt = Vec3(std::cos(0.3), 0.2, std::sin(0.3)).normalized();
  EXPECT_NEAR(subarc_support(a, tilt, o), R * Vec3(tilt.x(), 0, tilt.z()).norm() - tilt.dot(o), 1e-15);
}

// Against dense sampling over random sub-arcs (both bends, straight, nearly straight, quarter
// turns, far from the origin) and directions: never below a sampled point, never above the
// sampling by more than its resolution; the interior maximum is reached in many of them.
TEST(ArmBounds, SupportAgainstDenseSampling) {
  std::mt19937_64 rng(20261222);
  int interior = 0, arcs = 0;
  for (int c = 0; c < cases(1500); ++c) {
    for (const SubArc& a : bend_range_subarcs(rng, c)) {
      const Vec3 n = random_unit(rng), o = a.B0 + 0.5 * random_unit(rng);
      const double s = subarc_support(a, n, o);
      const int samples = 2000;
      double best = -std::numeric_limits<double>::infinity();
      for (int k = 0; k <= samples; ++k) best = std::max(best, n.dot(backbone_point(a.f0, a.kappa, k * a.len / samples) - o));
      const double h = a.len / samples, tol = 1e-13 * (1 + a.B0.cwiseAbs().maxCoeff());
      EXPECT_GE(s, best - tol) << "case " << c;
      EXPECT_LE(s, best + std::abs(a.kappa) * h * h + tol) << "case " << c;  // sampling misses ≤ κh²/8
      interior += best > std::max(n.dot(a.B0 - o), n.dot(a.B2 - o)) + 1e-9;
      ++arcs;
    }
  }
  EXPECT_GT(interior, arcs / 20);
}

TEST(ArmBounds, PieceShapeRecurrenceStaysFarWithinItsSlack) {
  // piece_shape's boundaries come from a rotation recurrence: against the direct arc_offset they
  // must err by far less than the slack added to every radius built from them (a twentieth here),
  // for every piece count up to the maximum, straight, tiny and quarter-turn bends.
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(0, 1);
  const double half_pi = 2 * std::atan(1.0);
  for (int c = 0; c < cases(3000); ++c) {
    const double len = 0.01 + 0.6 * u(rng);
    const double pick = u(rng);
    const double kappa = pick < 0.1 ? 0.0 : pick < 0.2 ? (u(rng) - 0.5) * 1e-9 : (2 * u(rng) - 1) * half_pi / len;
    const int pieces = std::array<int, 5>{1, 2, 8, 17, PieceShape::kMaxPieces}[c % 5];
    const PieceShape shape = piece_shape(kappa, len, pieces);
    ASSERT_EQ(shape.pieces, pieces);
    EXPECT_GT(shape.slack, 0);
    for (int k = 0; k + 1 < pieces; ++k) {
      const Vec3 exact = arc_offset(kappa, (k + 1) * shape.step);
      EXPECT_LE(std::abs(shape.x[k] - exact.x()), 0.05 * shape.slack) << "case " << c << " k " << k;
      EXPECT_LE(std::abs(shape.z[k] - exact.z()), 0.05 * shape.slack) << "case " << c << " k " << k;
    }
  }
}

TEST(ArmBounds, SegmentTriangleDistanceAgainstSampling) {
  // The capsule bound's segment–triangle distance: d ≤ D_N ≤ d + |seg|/(2N) for N samples.
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> u(0, 1);
  int zero = 0;
  for (int c = 0; c < cases(10000); ++c) {
    const Vec3 a = random_unit(rng), b = random_unit(rng), cc = random_unit(rng);
    const Vec3 p0 = 0.8 * u(rng) * random_unit(rng), p1 = p0 + (0.1 + u(rng)) * random_unit(rng);
    const double d = distance_segment_triangle(p0, p1, a, b, cc);
    const int n = 1000;
    double dn = INFINITY;
    for (int k = 0; k <= n; ++k) dn = std::min(dn, distance_point_triangle(p0 + (double(k) / n) * (p1 - p0), a, b, cc));
    EXPECT_LE(d, dn + 1e-15) << c;
    EXPECT_GE(d, dn - (p1 - p0).norm() / (2 * n) - 1e-15) << c;
    zero += d == 0;
  }
  EXPECT_GT(zero, cases(10000) / 20);
}

TEST(ArmBounds, SegmentTriangleWithAxesEqualsTheGeneralRoutine) {
  // The fast form (one side of the plane, edges skipped by their lines) against the general one,
  // over random, sliver and short-segment cases with the segment over, beside and across the triangle.
  std::mt19937_64 rng(45);
  std::uniform_real_distribution<double> u(0, 1);
  int fast = 0;
  for (int c = 0; c < cases(100000); ++c) {
    Vec3 v[3] = {random_unit(rng), random_unit(rng), random_unit(rng)};
    if (c % 7 == 0) v[2] = v[0] + (0.3 + u(rng)) * (v[1] - v[0]) + 1e-9 * random_unit(rng);  // sliver
    const TriangleAxes ax = triangle_axes(v[0], v[1], v[2]);
    const Vec3 centre = (v[0] + v[1] + v[2]) / 3.0;
    const double len = c % 5 == 0 ? 1e-6 * u(rng) : (0.01 + u(rng));
    const Vec3 p0 = centre + 1.5 * u(rng) * random_unit(rng), p1 = p0 + len * random_unit(rng);
    const double h0 = ax.normal.dot(p0 - v[0]), h1 = ax.normal.dot(p1 - v[0]);
    const double general = distance_segment_triangle(p0, p1, v[0], v[1], v[2]);
    const double with_axes = distance_segment_triangle(p0, p1, v, ax, h0, h1);
    EXPECT_NEAR(with_axes, general, 1e-14) << c;
    fast += (h0 > 0) == (h1 > 0);
  }
  EXPECT_GT(fast, cases(100000) / 3);  // the fast path was exercised
}

TEST(PointInMesh, RayParityAgreesWithWindingNumberAndAnalyticBox) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  const TriangleMesh box = make_box(Vec3(-0.5, -0.4, -0.3), Vec3(0.5, 0.4, 0.3));
  const TriangleMesh sphere = make_sphere_with_triangles(Vec3(0.1, 0, 0), 0.8, 1024);
  const TriangleMesh cyl = make_cylinder(Vec3(0, 0, -0.5), 0.4, 1.0, 24);
  const TriangleMesh clutter = make_box_clutter(Vec3(-1, -1, -1), Vec3(1, 1, 1), 8, 7);
  int inside = 0;
  for (const TriangleMesh* m : {&box, &sphere, &cyl, &clutter}) {
    const ObjectBVH bvh(*m);
    for (int k = 0; k < cases(10000) / 4; ++k) {
      // Half the points on a coarse grid that hits faces' planes, edges and vertices exactly.
      const Vec3 p = k % 2 ? Vec3(u(rng), u(rng), u(rng))
                           : Vec3(std::round(u(rng) * 10) / 10, std::round(u(rng) * 10) / 10, std::round(u(rng) * 10) / 10);
      const double wn = winding_number(p, *m);
      double surface = INFINITY;
      for (const auto& t : m->triangles)
        surface = std::min(surface, distance_point_triangle(p, m->vertices[t[0]], m->vertices[t[1]], m->vertices[t[2]]));
      if (surface > 1e-12) {  // off the surface, where containment is defined
        EXPECT_EQ(point_in_closed_mesh(p, bvh), std::abs(wn) > 0.5) << p.transpose();
        EXPECT_EQ(point_in_closed_mesh(p, *m), std::abs(wn) > 0.5);
        EXPECT_NEAR(std::abs(wn), std::round(std::abs(wn)), 1e-9);
      }
      if (m == &box && (p.cwiseAbs().array() < Eigen::Array3d(0.5, 0.4, 0.3)).all()) {
        EXPECT_TRUE(point_in_closed_mesh(p, bvh));
        ++inside;
      }
      if (m == &box && (p.cwiseAbs().array() > Eigen::Array3d(0.5, 0.4, 0.3)).any()) {
        EXPECT_FALSE(point_in_closed_mesh(p, bvh));
      }
    }
  }
  EXPECT_GT(inside, cases(10000) / 4 / 50);
}

TEST(ArmMeshBVH, PropertyBvhEqualsBruteForce) {
  // Bool identical; distance to 1e-12; the closest pair realises the distance, lies on the
  // reported triangle and on the arm's boundary.
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(0, 1);
  QueryOptions brute;
  brute.traversal = Traversal::brute_force;
  int hits = 0, inside_hits = 0, far_cases = 0, far_hits = 0;
  const int n = cases(10000);
  for (int c = 0; c < n; ++c) {
    const Arm arm = random_arm(rng);
    const CapModel caps = c % 2 ? CapModel::flat : CapModel::round;
    const TriangleMesh mesh = random_object(rng, arm, c % 50 == 7 ? 3 : c % 3);
    const ExactObject o = prepare_object(mesh);
    const PreparedArm pa = prepare_arm(arm, caps);
    const bool b1 = collide(pa, o), b0 = collide(pa, o, brute);
    ASSERT_EQ(b1, b0) << "case " << c;
    // The one-call form skips the bounds of sections beyond the root box (its thread-local arm
    // still holds the previous case's there): the same answer, with such sections seen.
    ASSERT_EQ(collide(arm, caps, o), b0) << "case " << c;
    if (!o.bvh.empty()) {
      bool some_far = false;
      for (const auto& s : pa.sections)
        some_far |= squared_distance_box_box(o.bvh.nodes()[0].lo, o.bvh.nodes()[0].hi, s.backbone_box.min(),
                                             s.backbone_box.max()) > 1.01 * s.w * s.w;
      far_cases += some_far, far_hits += some_far && b0;
    }
    const ArmMeshDistance d1 = distance(pa, o), d0 = distance(pa, o, brute);
    ASSERT_NEAR(d1.distance, d0.distance, 1e-12) << "case " << c;
    EXPECT_EQ(d1.collision, b1) << "case " << c;
    hits += b1;
    if (d1.collision && d1.triangle < 0) ++inside_hits;
    if (!d1.collision) {
      EXPECT_NEAR((d1.on_arm - d1.on_object).norm(), d1.distance, 1e-12);
      const auto& t = mesh.triangles[static_cast<std::size_t>(d1.triangle)];
      EXPECT_LT(distance_point_triangle(d1.on_object, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]), 1e-12);
      EXPECT_NEAR(signed_distance_point_arm(d1.on_arm, pa.arcs, caps).signed_distance, 0, 1e-9) << "case " << c;
    } else if (d1.triangle >= 0) {
      EXPECT_LE(signed_distance_point_arm(d1.on_object, pa.arcs, caps).signed_distance, 1e-9) << "case " << c;
    }
  }
  EXPECT_GT(hits, n / 5);
  EXPECT_LT(hits, n * 4 / 5);
  EXPECT_GT(inside_hits, 0);
  EXPECT_GT(far_hits, n / 50) << far_cases << " cases with a section beyond the root box";
}
