// Algorithm 4, NCS-CollisionCheck(seg_i, f_j), with Procedures 1-3 (§III-B). Literal: Procedure 1
// is flaw #4, Procedure 2 flaw #5, Procedure 3 flaw #6, the final H test flaw #7.
#include <algorithm>
#include <cmath>

#include "paper_internal.h"

namespace cdecom::paper::detail {

namespace {

using V2 = Eigen::Vector2d;

// A pair of "closest points" as a procedure returns it, with the distance it reports.
struct Pair {
  double d = 0;
  Vec3 p = Vec3::Zero(), q = Vec3::Zero();
  bool p_is_endpoint = false;  // p is p_{i-1} or p_i
};

// Procedure 1: d_min(cir_i, Q_j) via q' = proj_Q(c_i), p' = proj_P(q'), p = cir_i ∩ [c_i, p'),
// q = proj_Q(p). Crossing circles give r sin(alpha) - |h_c| instead of 0 (#4a).
Pair procedure1(const CurvedSection& cs, const Face& face) {
  // q' = c_i - h_c n and p' = q' - ((q' - c_i).y) y, so p' - c_i = -h_c n_P exactly; it is formed
  // that way to keep its direction free of the rounding noise of c_i (same point as the text's).
  const double h_c = checked(face.height(cs.c), "Procedure 1 height of c_i");
  const Vec3 nP = face.n - face.n.dot(cs.y) * cs.y;  // Q_j's normal seen in P_i, |nP| = sin(alpha)
  const double tol = 1e-15 * (cs.c.norm() + face.v[0].norm());
  Pair out;
  if (nP.norm() <= 1e-14) {
    // Q_j ∥ P_i: p' = c_i and the direction is 0/0 (#4b). Every circle point is at the same
    // height; reading: p = the arc's midpoint (on seg_i, so a foot in f_j reports a collision).
    out.p = cs.arc_midpoint();
  } else if (std::abs(h_c) <= tol) {
    // Q_j through c_i (within rounding): p' = c_i, 0/0. cir_i crosses Q_j on the line Q_j ∩ P_i;
    // reading: the crossing point on seg_i if there is one (distance 0), else the other one.
    const Vec3 u = cs.y.cross(face.n).normalized();
    const Vec3 a = cs.c + cs.r * u, b = cs.c - cs.r * u;
    out.p = cs.on_seg(a) || !cs.on_seg(b) ? a : b;
  } else {
    // "Connect p' and c_i ... a line segment that intersects cir_i at p": read as the ray from
    // c_i through p', so p exists also when p' is inside cir_i (the crossing case of #4a).
    out.p = cs.c - (h_c > 0 ? cs.r : -cs.r) * nP.normalized();
  }
  out.q = face.foot(out.p);
  out.d = checked(std::abs(face.height(out.p)), "Procedure 1 d_min(cir_i, Q_j)");
  return out;
}

// Procedure 2: d_min(p_{i/i-1}, f_j). Only the endpoint with the closer projection decides whether
// "q' is on f_j"; otherwise point-edge distances of both endpoints (#5).
Pair procedure2(const CurvedSection& cs, const Face& face) {
  const double hA = std::abs(face.height(cs.p0)), hB = std::abs(face.height(cs.p1));
  const Vec3 qA = face.foot(cs.p0), qB = face.foot(cs.p1);
  // "Denote the closer projection as q'". Reading on a tie: the endpoint whose foot is in f_j.
  bool useA = hA < hB || (hA == hB && (face.contains(qA) || !face.contains(qB)));
  Pair out;
  out.p_is_endpoint = true;
  if (face.contains(useA ? qA : qB)) {
    out.d = checked(useA ? hA : hB, "Procedure 2 d_min(p_{i/i-1}, Q_j)");
    out.p = useA ? cs.p0 : cs.p1;
    out.q = useA ? qA : qB;
    return out;
  }
  bool first = true;
  for (const Vec3* e : {&cs.p0, &cs.p1}) {
    for (std::size_t k = 0; k < face.v.size(); ++k) {
      const PointSegment ps = point_segment(*e, face.v[k], face.v[(k + 1) % face.v.size()]);
      if (first || ps.d < out.d) {
        out.d = ps.d;
        out.p = *e;
        out.q = ps.q;
        first = false;
      }
    }
  }
  checked(out.d, "Procedure 2 d_min(p_{i/i-1}, f_j)");
  return out;
}

// "The shortest distance from p_i and p_{i-1} to e_k" (Procedure 3, Fig. 6(b), 6(e)).
Pair endpoints_to_edge(const CurvedSection& cs, const Vec3& e0, const Vec3& e1) {
  const PointSegment a = point_segment(cs.p0, e0, e1), b = point_segment(cs.p1, e0, e1);
  Pair out;
  out.p_is_endpoint = true;
  if (a.d <= b.d) {
    out.d = a.d, out.p = cs.p0, out.q = a.q;
  } else {
    out.d = b.d, out.p = cs.p1, out.q = b.q;
  }
  return out;
}

// "The distance from p to e_k" for a circle point p.
Pair point_to_edge(const Vec3& p, const Vec3& e0, const Vec3& e1) {
  const PointSegment ps = point_segment(p, e0, e1);
  Pair out;
  out.d = ps.d, out.p = p, out.q = ps.q;
  return out;
}

void keep_min(Pair* best, bool* have, const Pair& cand) {
  if (!*have || cand.d < best->d) *best = cand, *have = true;
}

// Fig. 6(c)/(d)/(e) for one candidate circle point p on the line through c_i and p'.
Pair procedure3_else(const CurvedSection& cs, const Vec3& e0, const Vec3& e1, const Vec3& p,
                     bool pp_inside) {
  if (!cs.on_seg(p)) return endpoints_to_edge(cs, e0, e1);  // Fig. 6(e)
  if (!pp_inside) return point_to_edge(p, e0, e1);           // Fig. 6(c)
  // Fig. 6(d): "one of the vertices v of e_k is the closest point"; reading: both vertices, the
  // smaller distance |p'' - v| with p'' on the ray c_i -> proj_P(v) (p'' is not checked to be
  // on seg_i, as in the text). A vertex on the axis (0/0) uses the arc midpoint.
  Pair best;
  bool have = false;
  for (const Vec3* v : {&e0, &e1}) {
    Vec3 ppp;
    if (!cs.circle_point(cs.to2d(*v), &ppp)) ppp = cs.arc_midpoint();
    Pair cand;
    cand.d = (ppp - *v).norm(), cand.p = ppp, cand.q = *v;
    keep_min(&best, &have, cand);
  }
  return best;
}

// Procedure 3: d_min(seg_i, e_k) through the projection e_k^i of e_k onto P_i (#6).
Pair procedure3(const CurvedSection& cs, const Vec3& e0, const Vec3& e1) {
  const V2 A = cs.to2d(e0), B = cs.to2d(e1);  // e_k^i in the polar frame
  const V2 D = B - A;
  const double dd = D.squaredNorm();
  Pair best;
  bool have = false;
  // e_k^i ∩ cir_i: |A + t D| = r, t in [0, 1]. If several points, each is treated as "p" and the
  // smaller result kept (reading: more collisions).
  if (dd > 0) {
    const double bq = A.dot(D), cq = A.squaredNorm() - cs.r * cs.r;
    const double disc = bq * bq - dd * cq;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      for (double t : {(-bq - sq) / dd, (-bq + sq) / dd}) {
        if (t < 0 || t > 1) continue;
        const Vec3 p = cs.from2d(A + t * D);
        // Fig. 6(a): p on seg_i -> |p - e_k|; Fig. 6(b): else the endpoints.
        keep_min(&best, &have, cs.on_seg(p) ? point_to_edge(p, e0, e1) : endpoints_to_edge(cs, e0, e1));
      }
    }
  }
  if (have) return best;

  // Else: p' = projection of c_i on the line containing e_k^i, p = cir_i on the line c_i p'.
  V2 pp;
  if (dd > 0) {
    pp = A - (A.dot(D) / dd) * D;
  } else {
    // e_k ∥ y_i: e_k^i is a point and has no line (undefined). Reading: p' = that point.
    pp = A;
  }
  const bool pp_inside = CurvedSection::rho(pp) < cs.r;
  Vec3 p;
  if (cs.circle_point(pp, &p)) return procedure3_else(cs, e0, e1, p, pp_inside);
  // p' = c_i (0/0): the line through c_i and p' is e_k^i's own line, which meets cir_i at two
  // points; each is tried and the smaller result kept. A point e_k^i at c_i (edge on the torus
  // axis) has no line at all: the arc midpoint is used.
  if (dd > 0) {
    const V2 u = D / std::sqrt(dd);
    for (double sgn : {1.0, -1.0})
      keep_min(&best, &have, procedure3_else(cs, e0, e1, cs.from2d(sgn * cs.r * u), true));
    return best;
  }
  return procedure3_else(cs, e0, e1, cs.arc_midpoint(), true);
}

}  // namespace

void ncs_collision_check(const CurvedSection& cs, const Face& face, PaperTrace* tr) {
  // Alg 4 step 1: Procedure 1.
  Pair cur = procedure1(cs, face);
  tr->d_proc1 = cur.d;
  if (cur.d > cs.w) {
    tr->collide = false;
    tr->step = PaperStep::ncs_proc1_far;
    return;
  }
  bool q_on_face = face.contains(cur.q);
  // Alg 4 step 2: q on f_j but p off seg_i -> Procedure 2 (endpoints only, #5).
  if (q_on_face && !cs.on_seg(cur.p)) {
    cur = procedure2(cs, face);
    tr->d_proc2 = cur.d;
    if (cur.d > cs.w) {
      tr->collide = false;
      tr->step = PaperStep::ncs_proc2_far;
      return;
    }
    q_on_face = true;  // Procedure 2's q is on f_j by construction (inside, or on an edge)
  }
  // Alg 4 step 3: q not on f_j -> Procedure 3 over the edges; "d_min(seg_i, e_k)" read as the
  // minimum over all edges.
  if (!q_on_face) {
    bool have = false;
    Pair best;
    for (std::size_t k = 0; k < face.v.size(); ++k)
      keep_min(&best, &have, procedure3(cs, face.v[k], face.v[(k + 1) % face.v.size()]));
    cur = best;
    tr->d_proc3 = checked(cur.d, "Procedure 3 d_min(seg_i, e_k)");
    if (cur.d > cs.w) {
      tr->collide = false;
      tr->step = PaperStep::ncs_proc3_far;
      return;
    }
  }
  // Alg 4 final test: p interior -> collision; else "q on H_i or H_{i-1}" read as "q within the
  // slab between H_{i-1} and H_i" (#7).
  if (!cur.p_is_endpoint) {
    tr->collide = true;
    tr->step = PaperStep::ncs_interior;
    return;
  }
  const bool in = cs.in_slab(cur.q);
  tr->collide = in;
  tr->step = in ? PaperStep::ncs_cap_in_slab : PaperStep::ncs_cap_outside;
}

}  // namespace cdecom::paper::detail
