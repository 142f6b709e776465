// The literal CD-ECoM port (ICRA 2012): clear cases agree with the truth, each documented flaw of
// design note §3 is reproduced with the paper's (wrong) answer, and a random property test measures
// the paper's false-negative / false-positive rates against a brute-force flat-cap reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/paper/cd_ecom_2012.h"
#include "cdecom/query/arm_mesh.h"

using namespace cdecom;
using namespace cdecom::paper;

namespace {

const double kPi = std::acos(-1.0);
const double kDeg = kPi / 180.0;
using Poly = std::vector<Vec3>;

Section sec(double kappa, double s, double w, double phi = 0.0) { return {kappa, s, phi, w}; }
// Default scenario of design note §3: kappa = 1, s = pi/2, w = 0.1, base frame = world.
const Section kQuarter = sec(1.0, kPi / 2, 0.1);

PaperTrace check(const Section& S, const Poly& face, const Frame& F = Frame::Identity()) {
  return paper_section_face_check(F, S, face);
}

// ---- brute-force reference (flat caps, the paper's model) -----------------------------------------
// Exact point-triangle distance (Ericson, Real-Time Collision Detection §5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - a - t * d).norm();
}

// Distance from p to a convex polygon (fan triangles; segments and points for degenerate clips).
double point_polygon_distance(const Vec3& p, const Poly& poly) {
  if (poly.size() == 1) return (p - poly[0]).norm();
  if (poly.size() == 2) return point_segment_distance(p, poly[0], poly[1]);
  double d = 1e300;
  for (std::size_t k = 1; k + 1 < poly.size(); ++k)
    d = std::min(d, (p - closest_on_triangle(p, poly[0], poly[k], poly[k + 1])).norm());
  return d;
}

// Sutherland-Hodgman clip of a convex polygon to the half-space (x - P).n >= 0.
Poly clip(const Poly& in, const Vec3& P, const Vec3& n) {
  Poly out;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Vec3& a = in[k];
    const Vec3& b = in[(k + 1) % in.size()];
    const double fa = (a - P).dot(n), fb = (b - P).dot(n);
    if (fa >= 0) out.push_back(a);
    if ((fa > 0 && fb < 0) || (fa < 0 && fb > 0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
  }
  return out;
}

enum class Truth { collide, free, undecided };

struct Reference {
  Truth truth;
  double d_h;  // sampled distance, within [d, d + h/2] of the true flat distance d
  double h;
};

// Flat-cap truth by identity (I1) of design note §2 (needs |kappa| w < 1): split into sub-arcs of
// at most 90 deg, clip the face to each sub-arc's wedge W_j, and sample the sub-arc densely against
// the clipped polygon. dist(P(sigma), T ∩ W_j) is 1-Lipschitz in sigma, so the sampled minimum d_h
// satisfies d <= d_h <= d + h/2; cases with w < d_h <= w + h/2 are undecidable and are skipped.
Reference flat_reference(const Frame& F, const Section& S, const Poly& face, int samples = 2000) {
  const double theta = std::abs(S.kappa * S.s);
  const int m = std::max(1, static_cast<int>(std::ceil(theta / (kPi / 2) - 1e-12)));
  const double len = S.s / m;
  const int n = std::max(2, samples / m);
  const double h = len / n;
  double dh = 1e300;
  for (int j = 0; j < m; ++j) {
    const double sa = j * len, sb = (j + 1) * len;
    Poly poly = clip(face, backbone_point(F, S.kappa, sa), backbone_tangent(F, S.kappa, sa));
    if (!poly.empty()) poly = clip(poly, backbone_point(F, S.kappa, sb), -backbone_tangent(F, S.kappa, sb));
    if (poly.empty()) continue;
    for (int k = 0; k <= n; ++k)
      dh = std::min(dh, point_polygon_distance(backbone_point(F, S.kappa, sa + k * h), poly));
  }
  const double eps = 1e-12;
  Truth t = Truth::undecided;
  if (dh <= S.w - eps) t = Truth::collide;
  else if (dh > S.w + 0.5 * h + eps) t = Truth::free;
  return {t, dh, h};
}

Truth truth_of(const Section& S, const Poly& face, const Frame& F = Frame::Identity()) {
  return flat_reference(F, S, face).truth;
}

// Named points of design note §6 for kQuarter.
const Vec3 kA45(std::sqrt(0.5) - 1.0, 0.0, std::sqrt(0.5));  // arc(45 deg)
const Vec3 kU45(std::sqrt(0.5), 0.0, std::sqrt(0.5));        // outward radial at 45 deg
const Vec3 kY(0.0, 1.0, 0.0);

}  // namespace

// ================================ the reference itself ==============================================

TEST(PaperReference, AnalyticValuesOfDesignNote) {
  const Section straight = sec(0.0, 1.0, 0.1);
  // U6: a face just beyond the tip plane is free for flat caps; 0.05 inside the section collides.
  EXPECT_EQ(truth_of(straight, {{-1, -1, 1.05}, {1, -1, 1.05}, {0, 2, 1.05}}), Truth::free);
  EXPECT_EQ(truth_of(straight, {{-1, -1, 0.95}, {1, -1, 0.95}, {0, 2, 0.95}}), Truth::collide);
  // U7: plane x + z = c cutting the end-disc rim: c = 1.07 collides, c = 1.12 is free (flat).
  for (double c : {1.07, 1.12}) {
    const Reference r = flat_reference(Frame::Identity(), straight,
                                       {{-1, -1, c + 1}, {1, -1, c - 1}, {0, 2, c}});
    EXPECT_EQ(r.truth, c < 1.1 ? Truth::collide : Truth::free) << c;
  }
  // U8-like: a face at distance 0.1 +- 1e-3 from arc(45 deg), normal to the radial direction.
  const Vec3 v(-std::sqrt(0.5), 0, std::sqrt(0.5));
  for (double d0 : {0.099, 0.101}) {
    const Vec3 P = kA45 + d0 * kU45;
    const Reference r = flat_reference(Frame::Identity(), kQuarter,
                                       {P - 0.3 * v - 0.3 * kY, P + 0.3 * v - 0.3 * kY, P + 0.3 * kY});
    EXPECT_NEAR(r.d_h, d0, 1e-6);
    EXPECT_EQ(r.truth, d0 < 0.1 ? Truth::collide : Truth::free);
  }
  // U12: faces just below the base and just beyond the tip are free for flat caps.
  EXPECT_EQ(truth_of(kQuarter, {{-1, -1, -.05}, {1, -1, -.05}, {0, 2, -.05}}), Truth::free);
  EXPECT_EQ(truth_of(kQuarter, {{-1.05, -1, .5}, {-1.05, 1, .5}, {-1.05, 0, 2}}), Truth::free);
  // U14: the arc pierces the face at 30 deg.
  EXPECT_EQ(truth_of(kQuarter, {{-3, -1, .5}, {1, -1, .5}, {-1, 2, .5}}), Truth::collide);
}

// ================================ (1) clear cases agree with the truth ===========================

TEST(PaperClearCases, StraightSectionDeepPenetration) {
  const Section S = sec(0.0, 1.0, 0.1);
  // A face across the axis at mid-length: Alg 2 finds the crossing point, an interior p.
  const Poly across{{-1, -1, .5}, {1, -1, .5}, {0, 2, .5}};
  PaperTrace t = check(S, across);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ss_interior);
  EXPECT_EQ(truth_of(S, across), Truth::collide);
  // A face containing the whole axis (axis parallel to Q_j, d = 0).
  const Poly containing{{-1, 0, -1}, {1, 0, -1}, {0, 0, 3}};
  t = check(S, containing);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ss_interior);
  EXPECT_EQ(truth_of(S, containing), Truth::collide);
  // A face parallel to the axis at 0.05 < w whose foot region covers the axis.
  const Poly side{{.05, -.5, .2}, {.05, .5, .2}, {.05, 0, .8}};
  EXPECT_TRUE(check(S, side).collide);
  EXPECT_EQ(truth_of(S, side), Truth::collide);
}

TEST(PaperClearCases, CurvedSectionsDeepPenetration) {
  // kappa > 0: a face normal to the tangent at 45 deg, cut by P_i along the radial line (Case 4).
  const Poly normal45{kA45 + .5 * kU45 - .5 * kY, kA45 + .5 * kU45 + .5 * kY, kA45 - .5 * kU45};
  PaperTrace t = check(kQuarter, normal45);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::cs_case4);
  EXPECT_EQ(truth_of(kQuarter, normal45), Truth::collide);
  // kappa > 0: a small face around arc(30 deg) whose cut by P_i lies inside cs_i (Case 2).
  const double c30 = std::cos(30 * kDeg), s30 = std::sin(30 * kDeg);
  const Vec3 P30(c30 - 1, 0, s30), U30(c30, 0, s30);
  const Poly small30{P30 - .05 * kY, P30 + .05 * kY + .05 * U30, P30 + .05 * kY - .05 * U30};
  t = check(kQuarter, small30);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::cs_case2);
  EXPECT_EQ(truth_of(kQuarter, small30), Truth::collide);
  // kappa < 0: the mirror image; c_i = (1, 0, 0) and eq. (2) gives theta in [pi/2, pi].
  const Section neg = sec(-1.0, kPi / 2, 0.1);
  const Vec3 a(1 - std::sqrt(0.5), 0, std::sqrt(0.5)), u(-std::sqrt(0.5), 0, std::sqrt(0.5));
  const Poly mirror{a + .5 * u - .5 * kY, a + .5 * u + .5 * kY, a - .5 * u};
  t = check(neg, mirror);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::cs_case4);
  EXPECT_EQ(truth_of(neg, mirror), Truth::collide);
  // kappa < 0: a face parallel to P_i at 0.05 over the arc, reached through NCS.
  const Poly over{{.2, .05, .2}, {1.2, .05, .2}, {.7, .05, 1.2}};
  EXPECT_TRUE(check(neg, over).collide);
  EXPECT_EQ(truth_of(neg, over), Truth::collide);
}

TEST(PaperClearCases, FarFacesAreFree) {
  const Poly high{{-5, -5, 10}, {5, -5, 10}, {0, 5, 10}};
  const Poly corner{{5, 5, 5}, {6, 5, 5}, {5, 6, 5.5}};
  const Poly beside{{3, -1, 0}, {3, 1, 0}, {3, 0, 1}};  // cut by P_i, far outside the annulus
  for (const Section& S : {sec(0, 1, .1), kQuarter, sec(-1, kPi / 2, .1), sec(2.5, 1.0, .2)}) {
    for (const Poly* f : {&high, &corner, &beside}) {
      EXPECT_FALSE(check(S, *f).collide) << S.kappa;
      EXPECT_EQ(truth_of(S, *f), Truth::free) << S.kappa;
    }
  }
  EXPECT_EQ(check(kQuarter, high).step, PaperStep::ncs_proc1_far);
  EXPECT_EQ(check(sec(0, 1, .1), high).step, PaperStep::ss_plane_far);
}

TEST(PaperClearCases, MultiSectionArm) {
  Arm arm;
  arm.sections = {sec(1.0, kPi / 2, .1, 0.0), sec(-2.0, 0.6, .08, kPi / 3), sec(0.0, 0.7, .06, 1.0)};
  arm.base = Frame(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  arm.base.translation() = Vec3(0.3, -0.2, 0.5);
  const ArmFrames fk = forward_kinematics(arm);
  // A small face normal to the backbone at the middle of section i, crossing it there.
  auto crossing = [&](std::size_t i) {
    const Section& S = arm.sections[i];
    const Vec3 P = backbone_point(fk.start[i], S.kappa, S.s / 2);
    const Vec3 T = backbone_tangent(fk.start[i], S.kappa, S.s / 2);
    const Vec3 u = T.unitOrthogonal(), v = T.cross(u);
    return Poly{P + .15 * u, P - .075 * u + .13 * v, P - .075 * u - .13 * v};
  };
  TriangleMesh far = make_box(Vec3(5, 5, 5), Vec3(6, 6, 6));
  EXPECT_FALSE(paper_collide(arm, far));
  for (std::size_t i = 0; i < 3; ++i) {
    const Poly f = crossing(i);
    for (std::size_t j = 0; j < 3; ++j) {
      const bool expect = i == j;
      EXPECT_EQ(paper_section_face_collide(fk.start[j], arm.sections[j], f), expect) << i << j;
      EXPECT_EQ(flat_reference(fk.start[j], arm.sections[j], f).truth,
                expect ? Truth::collide : Truth::free) << i << j;
    }
    TriangleMesh mesh = far;  // the hit comes after 12 free faces
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), f.begin(), f.end());
    mesh.triangles.push_back({base, base + 1, base + 2});
    EXPECT_TRUE(paper_collide(arm, mesh)) << i;
  }
}

// ================================ (2) the flaws of design note §3, reproduced ======================

TEST(PaperFlaws, F1_StraightCapTiltedPlaneIsFalseNegative) {
  // #1 / U7: plane x + z = 1.07 cuts the tip disc rim; the foot of the tip lies beyond H_i.
  const Section S = sec(0.0, 1.0, 0.1);
  const Poly f{{-1, -1, 2.07}, {1, -1, 0.07}, {0, 2, 1.07}};
  const PaperTrace t = check(S, f);
  EXPECT_FALSE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ss_cap_outside);
  EXPECT_NEAR(*t.d_plane, 0.07 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(truth_of(S, f), Truth::collide);
}

TEST(PaperFlaws, F2_Case3NearestPointOnlyIsFalseNegative) {
  // #2 / U14: both ends of l at rho ~ 1.42 and l's point nearest c_i in the hole; the arc pierces
  // the face at 30 deg. Procedure 1 then returns 0.5 > w, so NCS does not rescue it.
  const Poly f{{-3, -1, .5}, {1, -1, .5}, {-1, 2, .5}};
  const PaperTrace t = check(kQuarter, f);
  EXPECT_FALSE(t.collide);
  EXPECT_EQ(t.cs_case, 3);
  EXPECT_EQ(t.step, PaperStep::ncs_proc1_far);
  EXPECT_NEAR(*t.d_proc1, 0.5, 1e-12);
  const Reference r = flat_reference(Frame::Identity(), kQuarter, f);
  EXPECT_EQ(r.truth, Truth::collide);
  EXPECT_LT(r.d_h, 1e-3);  // pierced: d = 0
}

TEST(PaperFlaws, F3_NonConvexSectorCase4IsFalsePositive) {
  // #3 / U20: Theta = 200 deg, w = 0.03; l from polar (0.85, 190 deg) to (5, 2 deg). Both angles
  // satisfy (2), so Case 4 says "collide"; l actually passes the annulus at -3 deg.
  const Section S = sec(1.0, 200 * kDeg, 0.03);
  const Vec3 A(-1.837087, 0, -.147601), B(3.996954, 0, .174497);
  const Poly f{{A.x(), -1, A.z()}, {2 * B.x() - A.x(), 1, 2 * B.z() - A.z()}, {A.x(), 1, A.z()}};
  const PaperTrace t = check(S, f);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::cs_case4);
  EXPECT_EQ(truth_of(S, f), Truth::free);  // round-model d = 0.046 > w, flat even larger
}

TEST(PaperFlaws, F3b_CollinearRayRuleIsFalsePositive) {
  // #3b: l runs from polar (0.5, 0 deg) to (1.5, 180 deg), along the ray L_{i,1} through the hole.
  const Poly f{{-2.5, -1, -1}, {1.5, 1, 1}, {-2.5, 1, 1}};
  const PaperTrace t = check(kQuarter, f);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::cs_case5);
  const Reference r = flat_reference(Frame::Identity(), kQuarter, f);
  EXPECT_EQ(r.truth, Truth::free);
  EXPECT_NEAR(r.d_h, 0.2143, 2e-4);
}

TEST(PaperFlaws, F4a_Procedure1CrossingCircleIsFalseNegative) {
  // #4a / U15: Q_j meets cir_i at ~101 deg (off the arc); Procedure 1 returns r sin(a) - |h_c|.
  const Poly f{{-.99, .084, .98}, {-.95, .1, 1.02}, {-1.03, .068, 1.02}};
  const PaperTrace t = check(kQuarter, f);
  EXPECT_FALSE(t.plane_cuts_face);
  EXPECT_FALSE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ncs_proc1_far);
  EXPECT_NEAR(*t.d_proc1, 0.297, 1e-3);
  EXPECT_EQ(truth_of(kQuarter, f), Truth::collide);  // round d = 0.0754 (at the tip), flat 0.08
}

TEST(PaperFlaws, F5_Procedure2OnlyCloserEndpointIsFalseNegative) {
  // #5, constructed: Q_j nearly parallel to P_i, heights 0.05 + 0.03 z along the arc. Procedure 1's
  // p = (-1, 0, -1) is off the arc with its foot in f_j, so Procedure 2 runs; p_{i-1} (height 0.05)
  // projects 0.5 outside the face, so it returns edge distances (~0.5) and ignores that p_i
  // (height 0.08) projects inside, 0.5 from the edges.
  Poly rect;
  for (const auto& xz : {std::pair{-1.5, -1.5}, {-0.5, -1.5}, {-0.5, 2.0}, {-1.5, 2.0}})
    rect.push_back({xz.first, -0.05 - 0.03 * xz.second, xz.second});
  const PaperTrace t = check(kQuarter, rect);
  EXPECT_FALSE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ncs_proc2_far);
  EXPECT_NEAR(*t.d_proc1, 0.02 / std::sqrt(1 + 0.03 * 0.03), 1e-12);
  EXPECT_NEAR(*t.d_proc2, 0.5025, 1e-3);
  // The truth on the face's two triangles (the reference takes triangles): d ~ 0.076 < w.
  const Poly t1{rect[0], rect[1], rect[2]}, t2{rect[0], rect[2], rect[3]};
  EXPECT_TRUE(truth_of(kQuarter, t1) == Truth::collide || truth_of(kQuarter, t2) == Truth::collide);
}

TEST(PaperFlaws, F6_Procedure3ProjectedEdgeIsFalseNegative) {
  // #6 / U15b: Procedure 1 gives 0.072 <= w with q not in f_j, Procedure 3 returns 0.476; the true
  // distance 0.0510 is from a vertex to the arc at 45 deg.
  const Poly f{{-.3, .05, .7}, {-1.4, .2, 0}, {-.6, .5, -.9}};
  const PaperTrace t = check(kQuarter, f);
  EXPECT_FALSE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ncs_proc3_far);
  EXPECT_NEAR(*t.d_proc1, 0.072, 1e-3);
  EXPECT_NEAR(*t.d_proc3, 0.476, 1e-3);
  const Reference r = flat_reference(Frame::Identity(), kQuarter, f);
  EXPECT_EQ(r.truth, Truth::collide);
  EXPECT_NEAR(r.d_h, 0.0510, 1e-4);
}

TEST(PaperFlaws, F8_WideSectionDiscsCrossingTheAxisIsFalseNegative) {
  // #8 / U21: w = 1.5 > r. The point P at polar (0.3, 225 deg) lies in the normal disc D(45 deg)
  // (1.3 from the arc along the radial line), but cs_i only admits theta in [0, 90 deg].
  const Section S = sec(1.0, kPi / 2, 1.5);
  const Vec3 P(-1 - 0.3 * std::sqrt(0.5), 0, -0.3 * std::sqrt(0.5));
  const Vec3 v(-std::sqrt(0.5), 0, std::sqrt(0.5));  // tangent at 45 deg
  EXPECT_NEAR((P - kA45).dot(v), 0.0, 1e-15);         // P is in the plane of D(45 deg) ...
  EXPECT_NEAR((P - kA45).norm(), 1.3, 1e-15);         // ... within its radius 1.5
  const Poly f{P + .03 * (-kY - v), P + .03 * (-kY + v), P + .06 * kY};  // centroid P
  const PaperTrace t = check(S, f);
  EXPECT_TRUE(t.plane_cuts_face);
  EXPECT_FALSE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ncs_cap_outside);
}

TEST(PaperFlaws, F9_TinyCurvatureCentreBasedIsFalsePositive) {
  // #9: s = 1, face x = x0 parallel to the arm, true d = x0 > w = 0.1. kappa == 0 takes Alg 2 and is
  // right; kappa = 1e-13 puts c_i 1e13 away and Case 2 accepts rho = r + 0.1002 within rounding.
  auto face = [](double x0) { return Poly{{x0, -.5, .2}, {x0, .5, .2}, {x0, 0, .8}}; };
  EXPECT_FALSE(check(sec(0.0, 1.0, 0.1), face(0.1002)).collide);
  const PaperTrace t = check(sec(1e-13, 1.0, 0.1), face(0.1002));
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::cs_case2);
  // At kappa = 1e-15 faces up to 0.11 away are reported.
  EXPECT_TRUE(check(sec(1e-15, 1.0, 0.1), face(0.11)).collide);
  EXPECT_FALSE(check(sec(1e-13, 1.0, 0.1), face(0.11)).collide);
  EXPECT_EQ(truth_of(sec(1e-13, 1.0, 0.1), face(0.11)), Truth::free);
}

TEST(PaperFlaws, F10_U19_NonConvexFace) {
  // U19: L-shaped hexagon in y = 0.05 around the arc, true d = sqrt(0.0425) = 0.206 > w.
  auto L = [](double x, double z) { return Vec3(x, 0.05, z); };
  const Vec3 h[6] = {L(-2, -1), L(-1.2, -1), L(-1.2, 1.2), L(1, 1.2), L(1, 2), L(-2, 2)};
  // Triangulated (as the loader does), the port gets it right: #10 does not bite on triangles.
  const Poly tris[4] = {{h[2], h[3], h[4]}, {h[2], h[4], h[5]}, {h[2], h[5], h[0]}, {h[2], h[0], h[1]}};
  for (const Poly& t : tris) {
    EXPECT_FALSE(check(kQuarter, t).collide);
    EXPECT_EQ(truth_of(kQuarter, t), Truth::free);
  }
  // A convex treatment (the hull) reports the 0.05 of the plane: the FP of #10.
  const PaperTrace hull = check(kQuarter, {h[0], h[1], h[3], h[4], h[5]});
  EXPECT_TRUE(hull.collide);
  EXPECT_NEAR(*hull.d_proc1, 0.05, 1e-15);
  // Fed the raw hexagon, the port's sign test finds the foot outside, and Procedure 3 gives 0.206.
  const PaperTrace raw = check(kQuarter, {h[0], h[1], h[2], h[3], h[4], h[5]});
  EXPECT_FALSE(raw.collide);
  EXPECT_NEAR(*raw.d_proc3, std::sqrt(0.0425), 1e-12);
}

TEST(PaperFlaws, F11_ArmInsideClosedObjectIsFalseNegative) {
  // #11: only faces are tested, so an arm strictly inside the box [-5, 5]^3 is reported free.
  Arm arm;
  arm.sections = {kQuarter, sec(-1.0, 1.0, .1, .5), sec(0.0, 1.0, .1)};
  EXPECT_FALSE(paper_collide(arm, make_box(Vec3(-5, -5, -5), Vec3(5, 5, 5))));
}

TEST(PaperFlaws, F12_NegativeCurvatureAngleRange) {
  // #12: kappa < 0 and |Theta| = 270 deg: eq. (2) gives [pi + s kappa, pi] = [-90, 180] deg, whose
  // negative part never matches a polar angle in [0, 2 pi). A face pierced at sigma = 240 deg is
  // missed; its mirror image for kappa > 0 (range [0, 270] deg) is found.
  const double zc = -std::sqrt(0.75);
  const Section neg = sec(-1.0, 1.5 * kPi, 0.1), pos = sec(1.0, 1.5 * kPi, 0.1);
  const Poly fneg{{1.4, -.3, zc}, {1.6, -.3, zc}, {1.5, .3, zc}};
  const Poly fpos{{-1.4, -.3, zc}, {-1.6, -.3, zc}, {-1.5, .3, zc}};
  EXPECT_FALSE(check(neg, fneg).collide);
  const PaperTrace t = check(pos, fpos);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::cs_case2);
  EXPECT_EQ(truth_of(neg, fneg), Truth::collide);
  EXPECT_EQ(truth_of(pos, fpos), Truth::collide);
}

// ================================ undefined steps: documented readings, no NaN ======================

TEST(PaperReadings, Procedure1PlaneParallelToP) {
  // U13 / #4b: Q_j ∥ P_i makes Procedure 1 0/0; reading: p = arc midpoint (foot inside -> collide).
  const Poly f{{-.8, .05, .3}, {.2, .05, .3}, {-.3, .05, 1.3}};
  const PaperTrace t = check(kQuarter, f);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(t.step, PaperStep::ncs_interior);
  EXPECT_NEAR(*t.d_proc1, 0.05, 1e-15);
  EXPECT_EQ(truth_of(kQuarter, f), Truth::collide);
}

TEST(PaperReadings, Procedure3EdgeParallelToBinormal) {
  // #6 / U11 variant: an edge ∥ y_i projects to a point (radius 1.05 at 45 deg); reading: p' = that
  // point. The face does not meet P_i, so this runs through Procedure 3. True d = sqrt(.05^2+.02^2).
  const Vec3 Q = kA45 + .05 * kU45, v(-std::sqrt(0.5), 0, std::sqrt(0.5));
  const Poly f{Q + .02 * kY, Q + kY, Q + .5 * kY + .3 * v};
  const PaperTrace t = check(kQuarter, f);
  EXPECT_FALSE(t.plane_cuts_face);
  ASSERT_TRUE(t.d_proc3.has_value());
  EXPECT_NEAR(*t.d_proc3, std::hypot(.05, .02), 1e-12);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(truth_of(kQuarter, f), Truth::collide);
}

TEST(PaperReadings, EdgeOnTorusAxisAndCoplanarFaces) {
  // U9: an edge on the torus axis (Procedure 3's p' = c_i and a point projection): finite, free.
  const PaperTrace axis = check(kQuarter, {{-1, -1, 0}, {-1, 1, 0}, {-2, 0, -1}});
  EXPECT_FALSE(axis.collide);
  ASSERT_TRUE(axis.d_proc3.has_value());
  EXPECT_TRUE(std::isfinite(*axis.d_proc3));
  // U18: coplanar faces (f_j in P_i, the cut is not a segment; reading: Alg 3 on each edge).
  EXPECT_TRUE(check(kQuarter, {{-.6, 0, .3}, {.4, 0, .3}, {-.1, 0, 1.3}}).collide);
  Poly hole;
  for (double deg : {45.0, 165.0, 285.0})
    hole.push_back({-1 + .5 * std::cos(deg * kDeg), 0, .5 * std::sin(deg * kDeg)});
  EXPECT_FALSE(check(kQuarter, hole).collide);  // d = 0.5
  EXPECT_EQ(truth_of(kQuarter, hole), Truth::free);
}

TEST(PaperReadings, InvalidInputThrowsInsteadOfNaN) {
  const Poly f{{-1, -1, .5}, {1, -1, .5}, {0, 2, .5}};
  EXPECT_THROW(check(sec(1.0, 0.0, 0.1), f), InputError);
  EXPECT_THROW(check(sec(1.0, 1.0, -0.1), f), InputError);
  EXPECT_THROW(check(sec(std::nan(""), 1.0, 0.1), f), InputError);
  EXPECT_THROW(check(kQuarter, {{0, 0, 0}, {1, 0, 0}}), InputError);
  // |kappa| so small that r_i^2 overflows: the centre-based formulas cannot run.
  EXPECT_THROW(check(sec(1e-200, 1.0, 0.1), f), InputError);
  // A degenerate (zero-area) face has no Q_j: handled through its edges, no NaN.
  EXPECT_TRUE(check(kQuarter, {kA45 - .5 * kU45, kA45 + .5 * kU45, kA45 + kU45}).collide);
  EXPECT_FALSE(check(kQuarter, {{3, 3, 3}, {4, 4, 4}, {5, 5, 5}}).collide);
}

TEST(PaperReadings, Procedure1PlaneThroughCentre) {
  // Q_j contains c_i (and the radial line at 45 deg): p' = c_i, 0/0. Reading: p = the crossing point
  // of cir_i on the arc, d = 0; q is outside f_j, so Procedure 3 decides (edge ∥ y_i again).
  const Vec3 Q = kA45 + .05 * kU45;
  const Poly f{Q + .02 * kY, Q + kY, Q + .5 * kY + .5 * kU45};
  const PaperTrace t = check(kQuarter, f);
  ASSERT_TRUE(t.d_proc1.has_value());
  EXPECT_LT(*t.d_proc1, 1e-12);
  ASSERT_TRUE(t.d_proc3.has_value());
  EXPECT_NEAR(*t.d_proc3, std::hypot(.05, .02), 1e-12);
  EXPECT_TRUE(t.collide);
  EXPECT_EQ(truth_of(kQuarter, f), Truth::collide);
}

// ================================ (3) random property test: measured FN / FP rates =================

namespace {

// Distance from the nearest vertex of `face` to the full circle cir_i of a curved section (the arc
// continued all round): Procedure 3's Fig. 6(d) measures to it, not to the arc.
double vertex_to_circle(const Frame& F, const Section& S, const Poly& face) {
  const Vec3 c = F.translation() - F.linear().col(0) / S.kappa, y = F.linear().col(1);
  const double r = 1 / std::abs(S.kappa);
  double d = 1e300;
  for (const Vec3& v : face) {
    const double h = (v - c).dot(y);
    d = std::min(d, std::hypot((v - c - h * y).norm() - r, h));
  }
  return d;
}

struct Rates {
  int tp = 0, fn = 0, fp = 0, tn = 0, skipped = 0;
  int fp_near_circle = 0;  // false alarms with a face vertex within w of cir_i
  std::map<PaperStep, int> fn_by_step, fp_by_step;  // the step that gave the wrong answer
  double fn_rate() const { return tp + fn ? double(fn) / (tp + fn) : 0.0; }
  double fp_rate() const { return fp + tn ? double(fp) / (fp + tn) : 0.0; }
};

// Uniform in [0, 1) from 53 bits, and a uniform direction by rejection from the cube: unlike the
// std:: distributions, the same draws on every standard library, so the counts below are portable.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Vec3 random_unit(std::mt19937_64& rng) {
  for (;;) {
    const Vec3 v(2 * uniform(rng) - 1, 2 * uniform(rng) - 1, 2 * uniform(rng) - 1);
    const double n = v.norm();
    if (n > 1e-3 && n <= 1) return v / n;
  }
}

// One random section (kappa == 0 exactly when straight; curved with |Theta| in [lo, hi] * pi,
// |kappa| w < 0.9) at a random base pose, against a random triangle placed near its backbone:
// a centre within 2.5 w of a backbone point, vertices at a log-uniform size from 0.3 w to 2 s.
Rates random_cases(std::uint64_t seed, int n, bool straight, double lo, double hi) {
  std::mt19937_64 rng(seed);
  auto U = [](std::mt19937_64& g) { return uniform(g); };
  Rates r;
  for (int i = 0; i < n; ++i) {
    Section S;
    S.w = 0.03 + 0.22 * U(rng);
    if (straight) {
      S.kappa = 0.0;
      S.s = 0.3 + 1.7 * U(rng);
    } else {
      const double k = (0.3 + 2.7 * U(rng)) * (U(rng) < 0.5 ? -1.0 : 1.0);
      S.kappa = k;
      S.s = (lo + (hi - lo) * U(rng)) * kPi / std::abs(k);
      if (std::abs(k) * S.w >= 0.9) S.w = 0.9 * U(rng) / std::abs(k) + 1e-3;
    }
    S.phi = 2 * kPi * U(rng);
    Arm arm;
    arm.sections = {S};
    arm.base = Frame(Eigen::AngleAxisd(2 * kPi * U(rng), random_unit(rng)));
    arm.base.translation() = Vec3(U(rng), U(rng), U(rng)) * 2.0 - Vec3::Ones();
    const Frame F = forward_kinematics(arm).start[0];
    const Vec3 P = backbone_point(F, S.kappa, S.s * U(rng));
    const Vec3 X = P + 2.5 * S.w * U(rng) * random_unit(rng);
    const double size = 0.3 * S.w * std::pow(2.0 * S.s / (0.3 * S.w), U(rng));
    const Poly tri{X + size * random_unit(rng), X + size * random_unit(rng), X + size * random_unit(rng)};
    const Truth truth = flat_reference(F, S, tri).truth;
    if (truth == Truth::undecided) {
      ++r.skipped;
      continue;
    }
    const PaperTrace t = paper_section_face_check(F, S, tri);
    if (truth == Truth::collide) (t.collide ? r.tp : r.fn)++;
    else (t.collide ? r.fp : r.tn)++;
    if (truth == Truth::collide && !t.collide) ++r.fn_by_step[t.step];
    if (truth == Truth::free && t.collide) {
      ++r.fp_by_step[t.step];
      r.fp_near_circle += S.kappa != 0 && vertex_to_circle(F, S, tri) <= S.w;
    }
  }
  return r;
}

void print(const char* name, const Rates& r) {
  std::printf("[ paper rates ] %-34s collisions %5d: missed %4d (FN %5.1f %%) | free %5d: false alarms %3d "
              "(FP %4.2f %%) | skipped %d\n",
              name, r.tp + r.fn, r.fn, 100 * r.fn_rate(), r.fp + r.tn, r.fp, 100 * r.fp_rate(), r.skipped);
  for (const auto& [step, count] : r.fn_by_step) std::printf("                  missed by  %-36s %4d\n", to_string(step), count);
  for (const auto& [step, count] : r.fp_by_step) std::printf("                  false alarm by %-32s %4d\n", to_string(step), count);
}

// What one seeded set gave when the bounds were set: counts of outcomes and of the step that
// answered wrongly. Deterministic (the draws above are spelled out), so the bands are narrow.
struct Measured {
  int collisions, fn, free, fp, skipped;
  std::map<PaperStep, int> fn_by_step, fp_by_step;
};

// Within a few percent (at least 2 cases, for floating-point flips of borderline cases) of the
// measured count: a change of the port's behaviour moves these by more.
void expect_about(int actual, int measured, const std::string& what) {
  EXPECT_NEAR(actual, measured, std::max(2, 3 * measured / 100)) << what;
}

void expect_measured(const Rates& r, const Measured& m, const std::string& name) {
  expect_about(r.tp + r.fn, m.collisions, name + ": true collisions");
  expect_about(r.fn, m.fn, name + ": missed");
  expect_about(r.fp + r.tn, m.free, name + ": truly free");
  expect_about(r.fp, m.fp, name + ": false alarms");
  expect_about(r.skipped, m.skipped, name + ": skipped");
  // Every step that gave a wrong answer, and only those, as measured.
  for (const auto* by : {&r.fn_by_step, &r.fp_by_step}) {
    const auto& expected = by == &r.fn_by_step ? m.fn_by_step : m.fp_by_step;
    const std::string kind = by == &r.fn_by_step ? ": missed by " : ": false alarm by ";
    for (const auto& [step, count] : *by) EXPECT_TRUE(expected.count(step)) << name << kind << to_string(step) << " " << count;
    for (const auto& [step, count] : expected)
      expect_about(by->count(step) ? by->at(step) : 0, count, name + kind + to_string(step));
  }
}

}  // namespace

TEST(PaperRandom, FalseNegativeAndFalsePositiveRates) {
  // Rates per (section, face) pair, one random section against one random triangle near its arc.
  // Design note §3 measured ~28 % missed collisions on curved sections (most through Procedure 1,
  // #4a) and ~13 % on straight ones (the cap logic, #1); here 27.2 % and 10.1 %. False alarms are
  // not 0: the literal Fig. 6(d) step of Procedure 3 measures |p'' - v| with p'' on cir_i but not
  // necessarily on seg_i (the text does not check it), and Procedure 3's pair can sit beyond H_i
  // (#7); both surface as "Alg 4: p interior" (with the p'' check the prototype reading gives ~0.05 %).
  // Per pair, not the validation table's per whole-arm configuration (teapot: 30.7 % FP, 0.22 % FN):
  // one section whose circle cir_i, continued past the arc, runs through the object flags many faces
  // at once (the arm is then a false positive), and a collision is missed only if all of its ~160
  // colliding pairs are (measured on the teapot); WholeArmConfigurationsCompoundThePairRates links them.
  const Rates curved = random_cases(20120514, 8000, false, 0.05, 0.95);
  const Rates straight = random_cases(20120515, 4000, true, 0, 0);
  const Rates wide = random_cases(20120516, 2000, false, 1.0, 1.9);  // Theta > pi: #3, #12
  print("curved, |Theta| < 0.95 pi", curved);
  print("straight (Alg 2)", straight);
  print("curved, pi < |Theta| < 1.9 pi", wide);
  // Measured: curved FN 27.2 %, FP 1.28 %; straight FN 10.1 %, FP 0; wide FN 32.2 %, FP 0.66 %.
  using S = PaperStep;
  expect_measured(curved,
                  {3938, 1070, 4051, 52, 11,
                   {{S::ncs_proc1_far, 878}, {S::ncs_proc3_far, 68}, {S::ncs_cap_outside, 124}},
                   {{S::ncs_interior, 52}}},
                  "curved");
  // Straight sections never give a false alarm, and every miss is Alg 2's "q not on H" (#1).
  expect_measured(straight, {2006, 203, 1993, 0, 1, {{S::ss_cap_outside, 203}}, {}}, "straight");
  EXPECT_EQ(straight.fp, 0);
  // Every false alarm is the Fig. 6(d) reading: a vertex within w of cir_i, off the arc.
  EXPECT_EQ(curved.fp_near_circle, curved.fp);
  EXPECT_EQ(wide.fp_near_circle, wide.fp);
  expect_measured(wide,
                  {934, 301, 1063, 7, 3,
                   {{S::ncs_proc1_far, 237}, {S::ncs_proc2_far, 4}, {S::ncs_proc3_far, 46}, {S::ncs_cap_outside, 14}},
                   {{S::ncs_interior, 7}}},
                  "wide");
}

namespace {

// random_configurations of cdecom_io (the same draws, spelled out there too) for the arm of
// datasets/arms/octarm.json: kappa in [-c, c], s in [lo, hi], phi in [-pi, pi) per section.
std::vector<Arm> octarm_random_configurations(std::size_t count, std::uint64_t seed) {
  struct Range { double w, s_lo, s_hi, kappa_max; };
  const Range ranges[] = {{0.045, 0.25, 0.40, 8}, {0.035, 0.20, 0.35, 10}, {0.025, 0.15, 0.30, 12}};
  std::mt19937_64 rng(seed);
  auto U = [&](double lo, double hi) { return lo + (hi - lo) * uniform(rng); };
  std::vector<Arm> out(count);
  for (Arm& arm : out)
    for (const Range& r : ranges) {
      Section sec;
      sec.kappa = U(-r.kappa_max, r.kappa_max);
      sec.s = U(r.s_lo, r.s_hi);
      sec.phi = U(-kPi, kPi);
      sec.w = r.w;
      arm.sections.push_back(sec);
    }
  return out;
}

}  // namespace

TEST(PaperRandom, WholeArmConfigurationsCompoundThePairRates) {
  // The validation's sphere scene (datasets/scenes/sphere.json: 2,024 triangles, closed) with its
  // random:400 set (seed 2012, flat caps): results/validation/validation-sphere-random400-flat-summary.md
  // reports the port at 36 false positives of 215 free configurations (16.7 %) and 0 false
  // negatives of 185. exact (cdecom::collide) agrees with the oracle on all 400: it is the truth here.
  const TriangleMesh sphere = make_sphere_with_triangles(Vec3(0, 0, 0.41), 0.18, 2000);
  const ExactObject object = prepare_object(sphere);
  const std::vector<Arm> configs = octarm_random_configurations(400, 2012);
  int free = 0, fp = 0, collisions = 0, fn = 0, false_pairs = 0, near_circle = 0;
  std::map<int, int> per_fp;  // false pairs in one false-positive configuration -> configurations
  for (const Arm& arm : configs) {
    const bool truth = collide(arm, CapModel::flat, object), paper = paper_collide(arm, sphere);
    if (truth) {
      ++collisions;
      fn += !paper;
      continue;
    }
    ++free;
    fp += paper;
    // In a free configuration every (section, face) pair the port flags is a false alarm.
    const ArmFrames fk = forward_kinematics(arm);
    int flagged = 0;
    for (const auto& tri : sphere.triangles) {
      const Poly t{sphere.vertices[tri[0]], sphere.vertices[tri[1]], sphere.vertices[tri[2]]};
      for (std::size_t i = 0; i < arm.sections.size(); ++i) {
        if (!paper_section_face_collide(fk.start[i], arm.sections[i], t)) continue;
        ++flagged;
        near_circle += vertex_to_circle(fk.start[i], arm.sections[i], t) <= arm.sections[i].w;
      }
    }
    EXPECT_EQ(flagged > 0, paper);
    false_pairs += flagged;
    if (paper) ++per_fp[flagged];
  }
  std::printf("[ paper rates ] sphere, random400: %d of %d free configurations flagged (FP %.1f %%), %d of %d "
              "collisions missed; %d false (section, face) pairs, %d with a vertex within w of cir_i; false "
              "pairs per false-positive configuration:",
              fp, free, 100.0 * fp / free, fn, collisions, false_pairs, near_circle);
  for (const auto& [k, n] : per_fp) std::printf(" %d:%d", k, n);
  std::printf("\n");
  // The validation table's row, reproduced.
  EXPECT_EQ(free + collisions, 400);
  expect_about(free, 215, "free configurations");
  expect_about(fp, 36, "false-positive configurations");
  expect_about(fn, 0, "false-negative configurations");
  // Same mechanism as per pair: every false pair is Fig. 6(d)'s vertex near cir_i. But false pairs
  // cluster (~17 per false-positive configuration, measured 609 in 36): a section whose circle,
  // continued beyond the arc, passes through the object flags many faces at once, so the
  // per-configuration rate (16.7 %) is an order of magnitude above the per-pair one (~1 %).
  expect_about(false_pairs, 609, "false pairs");
  EXPECT_EQ(near_circle, false_pairs);
  EXPECT_GE(per_fp.begin()->first, 2);  // no false-positive configuration rests on a single pair
}
