// Algorithm 2, SS-CollisionCheck(seg_i, f_j): a straight section (kappa_i == 0) against a face.
// Deliberately literal: the end-cap logic is flaw #1 (and #1b, #7 of the design note).
#include <algorithm>
#include <cmath>

#include "cdecom/kinematics/forward.h"
#include "paper_internal.h"

namespace cdecom::paper::detail {

namespace {

// The part [t0, t1] of the feet A' + t (B' - A') of a segment parallel to Q_j that lies in f_j
// (convex clip in the plane); false when empty.
bool feet_inside(const Face& face, const Vec3& A, const Vec3& B, double* t_mid) {
  if (face.degenerate) return false;
  const Vec3 Af = face.foot(A), Bf = face.foot(B);
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : face.v) centroid += v;
  centroid /= static_cast<double>(face.v.size());
  double lo = 0.0, hi = 1.0;
  for (std::size_t k = 0; k < face.v.size(); ++k) {
    const Vec3& a = face.v[k];
    const Vec3& b = face.v[(k + 1) % face.v.size()];
    Vec3 m = face.n.cross(b - a);  // in-plane edge normal, oriented toward the centroid
    if (m.dot(centroid - a) < 0) m = -m;
    const double f0 = m.dot(Af - a), f1 = m.dot(Bf - a);  // f(t) = f0 + t (f1 - f0) >= 0
    const double df = f1 - f0;
    if (df == 0) {
      if (f0 < 0) return false;
    } else if (df > 0) {
      lo = std::max(lo, -f0 / df);
    } else {
      hi = std::min(hi, -f0 / df);
    }
  }
  if (!(lo <= hi)) return false;
  *t_mid = 0.5 * (lo + hi);
  return true;
}

}  // namespace

void ss_collision_check(const Frame& F, const Section& sec, const Face& face, PaperTrace* tr) {
  const Vec3 A = F.translation();                      // p_{i-1}
  const Vec3 B = backbone_point(F, sec.kappa, sec.s);  // p_i = p_{i-1} + s z_i
  const Vec3 z = F.linear().col(2);
  const double w = sec.w;

  // Alg 2 step 1: d(seg_i, Q_j) with closest points p on seg_i and q on Q_j.
  const double hA = checked(face.height(A), "Alg 2 d(seg_i, Q_j)");
  const double hB = checked(face.height(B), "Alg 2 d(seg_i, Q_j)");
  double t;
  double d;
  if (hA == hB) {
    // Axis parallel to Q_j: p is not unique. Reading: an axis point whose foot is in f_j when one
    // exists (then "q in f_j" and, if interior, "collision"), else the midpoint (#1b).
    d = std::abs(hA);
    if (!feet_inside(face, A, B, &t)) t = 0.5;
  } else if (hA * hB <= 0) {
    t = hA / (hA - hB);  // the axis crosses Q_j: p = q is the crossing point, d = 0
    d = 0.0;
  } else {
    t = std::abs(hA) < std::abs(hB) ? 0.0 : 1.0;
    d = std::min(std::abs(hA), std::abs(hB));
  }
  Vec3 p = A + t * (B - A);
  Vec3 q = d == 0.0 ? p : face.foot(p);
  tr->d_plane = d;
  if (!(d <= w)) {
    tr->collide = false;
    tr->step = PaperStep::ss_plane_far;
    return;
  }

  // Alg 2 step 2: q not in f_j -> edges. Reading of "d_min(seg_i, e_k)": the minimum over all
  // edges (the stricter per-edge early exit of #1b would report fewer collisions).
  if (!face.contains(q)) {
    SegmentSegment best{0, 0, Vec3::Zero(), Vec3::Zero()};
    bool first = true;
    for (std::size_t k = 0; k < face.v.size(); ++k) {
      const SegmentSegment ss = segment_segment(A, B, face.v[k], face.v[(k + 1) % face.v.size()]);
      if (first || ss.d < best.d) best = ss, first = false;
    }
    tr->d_edges = checked(best.d, "Alg 2 d_min(seg_i, e_k)");
    if (best.d > w) {
      tr->collide = false;
      tr->step = PaperStep::ss_edges_far;
      return;
    }
    t = best.s;
    p = best.p;
    q = best.q;
  }

  // Alg 2 step 3: "p is not on p_{i-1} or p_i" -> collision.
  if (t > 0.0 && t < 1.0) {
    tr->collide = true;
    tr->step = PaperStep::ss_interior;
    return;
  }
  // "q is on H_{i-1} (or H_i)" read as "q within the slab 0 <= (q - p_{i-1}).z <= s" (#1).
  const double h = (q - A).dot(z);
  const bool in_slab = h >= 0.0 && (q - B).dot(z) <= 0.0;
  tr->collide = in_slab;
  tr->step = in_slab ? PaperStep::ss_cap_in_slab : PaperStep::ss_cap_outside;
}

}  // namespace cdecom::paper::detail
