#pragma once
// Internal pieces of the literal CD-ECoM port (cdecom/paper/cd_ecom_2012.h). The geometry here is
// the paper's own (centre-based, polar about c_i); it is deliberately independent of the exact kernel.
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/paper/cd_ecom_2012.h"
#include "cdecom/types.h"

namespace cdecom::paper::detail {

// Throws InputError when a step of the paper produced a non-finite value (e.g. c_i overflowed), so no
// answer is ever derived silently from a NaN comparison.
double checked(double value, const char* step);

// A face f_j with its supporting plane Q_j (paper §II-D: convex planar polygon).
struct Face {
  std::vector<Vec3> v;
  Vec3 n = Vec3::UnitZ();   // unit normal of Q_j (Newell)
  bool degenerate = false;  // zero area: Q_j is undefined, see make_face

  // "q is (not) in f_j": q on Q_j inside the polygon, boundary included. Convex sign test, so a
  // non-convex face is treated as the paper treats every face (#10).
  bool contains(const Vec3& q) const;
  // Signed height of a point above Q_j.
  double height(const Vec3& p) const { return (p - v[0]).dot(n); }
  Vec3 foot(const Vec3& p) const { return p - height(p) * n; }
};

Face make_face(const std::vector<Vec3>& vertices);  // throws InputError on < 3 or non-finite vertices

struct PointSegment {
  double d;
  Vec3 q;  // closest point on the segment
};
PointSegment point_segment(const Vec3& p, const Vec3& a, const Vec3& b);

struct SegmentSegment {
  double d;
  double s;  // parameter of p on [a0, a1]
  Vec3 p, q;
};
// Closest points of [a0,a1] and [b0,b1]. Parallel segments have no unique pair; the pair returned
// then has p at the middle of the overlap of b's shadow on a (an interior p when one exists), the
// reading that makes Alg 2's "p is not an endpoint" fire (more collisions, #1b).
SegmentSegment segment_segment(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

// A curved section in the paper's terms (§II-A, §II-C).
struct CurvedSection {
  Vec3 o, x, y, z;  // frame F_i; P_i is the plane through o with normal y
  double kappa = 0, s = 0, w = 0;
  double r = 0;     // r_i = 1/|kappa_i|
  Vec3 c;           // c_i = o - x/kappa (on -x for kappa > 0, on +x for kappa < 0)
  double theta_min = 0, theta_max = 0;  // eq. (2)
  Vec3 p0, p1;      // p_{i-1}, p_i
  Vec3 t0, t1;      // normals of H_{i-1} and H_i (backbone tangents)

  CurvedSection(const Frame& F, const Section& sec);

  Eigen::Vector2d to2d(const Vec3& v) const { return {(v - c).dot(x), (v - c).dot(z)}; }
  Vec3 from2d(const Eigen::Vector2d& a) const { return c + a.x() * x + a.y() * z; }
  static double rho(const Eigen::Vector2d& a);
  static double theta(const Eigen::Vector2d& a);  // polar angle in [0, 2*pi)
  bool rho_ok(double rho) const { return r - w <= rho && rho <= r + w; }               // eq. (1)
  bool theta_ok(double th) const { return theta_min <= th && th <= theta_max; }        // eq. (2)
  bool on_seg(const Vec3& circle_point) const { return theta_ok(theta(to2d(circle_point))); }
  // The point of cir_i on the ray from c_i along the in-plane vector a; false when a = 0 (0/0).
  bool circle_point(const Eigen::Vector2d& a, Vec3* out) const;
  Vec3 arc_midpoint() const;  // c_i + r (cos, sin) of the mid angle of eq. (2)
  // "q is on H_{i-1} or H_i", read generously as "q is within the slab between them" (#1, #7).
  bool in_slab(const Vec3& q) const { return (q - p0).dot(t0) >= 0 && (q - p1).dot(t1) <= 0; }
};

struct CsResult {
  int cs_case = 0;  // 1..5, 0 when no case applied
  bool collide = false;
};
// Algorithm 3 on the segment l = [v1, v2] of P_i cut by f_j.
CsResult cs_collision_check(const CurvedSection& cs, const Vec3& v1, const Vec3& v2);

// Algorithm 2 (straight section) and Algorithm 4 (curved, no cross-section hit); fill the trace.
void ss_collision_check(const Frame& F, const Section& sec, const Face& face, PaperTrace* trace);
void ncs_collision_check(const CurvedSection& cs, const Face& face, PaperTrace* trace);

// Algorithm 1's body for one (section, face) pair.
PaperTrace section_face(const Frame& F, const Section& sec, const Face& face);

}  // namespace cdecom::paper::detail
