// Algorithm 3, CS-CollisionCheck(cs_i, l_j^i): the segment l = P_i ∩ f_j against the fan-shaped
// cross section cs_i (eq. (1), (2)). Literal: Case 3 is flaw #2, Cases 4-5 assume a convex sector
// (#3), Case 5's collinear rule is #3b, and cs_i ignores discs crossing the axis when w >= r (#8).
#include <algorithm>
#include <cmath>

#include "paper_internal.h"

namespace cdecom::paper::detail {

namespace {

using V2 = Eigen::Vector2d;

double cross2(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct RayHit {
  bool hit = false;
  bool collinear = false;
  double rho = 0;  // rho_int^k, distance from c_i of the intersection point
};

// l = [V1, V2] against the ray L from the pole (origin of the 2-D polar frame) along unit u.
RayHit segment_ray(const V2& V1, const V2& V2p, const V2& u) {
  RayHit h;
  const V2 D = V2p - V1;
  const double denom = cross2(D, u);
  const double scale = D.norm() + V1.norm();
  if (std::abs(denom) <= 1e-12 * D.norm()) {
    // Parallel (or l is a point). Case 5's "l is colinear to the ray": read with a relative
    // tolerance and only when l overlaps the ray itself (rho >= 0 side), as its precondition needs.
    if (std::abs(cross2(V1, u)) <= 1e-12 * scale && std::max(V1.dot(u), V2p.dot(u)) >= 0) {
      h.hit = true;
      h.collinear = true;
      h.rho = std::max(0.0, std::min(V1.dot(u), V2p.dot(u)));
    }
    return h;
  }
  const double t = -cross2(V1, u) / denom;
  if (t < 0 || t > 1) return h;
  const double lambda = (V1 + t * D).dot(u);
  if (lambda < 0) return h;
  h.hit = true;
  h.rho = lambda;
  return h;
}

}  // namespace

CsResult cs_collision_check(const CurvedSection& cs, const Vec3& v1, const Vec3& v2) {
  const V2 V1 = cs.to2d(v1), V2p = cs.to2d(v2);
  const double rho1 = checked(CurvedSection::rho(V1), "Alg 3 rho_1");
  const double rho2 = checked(CurvedSection::rho(V2p), "Alg 3 rho_2");
  const double th1 = CurvedSection::theta(V1), th2 = CurvedSection::theta(V2p);
  const double lower = cs.r - cs.w, upper = cs.r + cs.w;

  // Case 1: both below the lower bound for rho (l in the hole) -> free.
  if (std::max(rho1, rho2) < lower) return {1, false};
  // Case 2: a vertex satisfies (1) and (2) -> collision.
  if ((cs.rho_ok(rho1) && cs.theta_ok(th1)) || (cs.rho_ok(rho2) && cs.theta_ok(th2))) return {2, true};
  // Case 3: both above the upper bound: only the point q of l nearest to c_i is tested (#2).
  if (std::min(rho1, rho2) > upper) {
    const V2 D = V2p - V1;
    const double dd = D.squaredNorm();
    const double t = dd > 0 ? std::clamp(-V1.dot(D) / dd, 0.0, 1.0) : 0.0;
    const V2 q = V1 + t * D;
    return {3, cs.rho_ok(CurvedSection::rho(q)) && cs.theta_ok(CurvedSection::theta(q))};
  }
  // Case 4: both angles satisfy (2) -> collision; assumes a convex sector (#3).
  if (cs.theta_ok(th1) && cs.theta_ok(th2)) return {4, true};

  // Case 5: l against the two bounding rays L_{i,1} (theta_min) and L_{i,2} (theta_max).
  const RayHit hits[2] = {
      segment_ray(V1, V2p, {std::cos(cs.theta_min), std::sin(cs.theta_min)}),
      segment_ray(V1, V2p, {std::cos(cs.theta_max), std::sin(cs.theta_max)})};
  const int nhit = int(hits[0].hit) + int(hits[1].hit);
  if (nhit == 0) return {0, false};
  if (hits[0].collinear || hits[1].collinear) return {5, true};  // colinear -> collision (#3b)
  for (const RayHit& h : hits)
    if (h.hit && cs.rho_ok(h.rho)) return {5, true};  // Fig. 5(e)
  if (nhit == 2 && ((hits[0].rho > upper && hits[1].rho < lower) ||
                    (hits[1].rho > upper && hits[0].rho < lower)))
    return {5, true};  // Fig. 5(f)
  if (nhit == 1) {
    const RayHit& h = hits[0].hit ? hits[0] : hits[1];
    const double th_small = rho1 <= rho2 ? th1 : th2;  // vertex of l with the smaller rho
    const double th_great = rho1 <= rho2 ? th2 : th1;  // vertex of l with the greater rho
    if (h.rho > upper && cs.theta_ok(th_small)) return {5, true};  // Fig. 5(g)
    if (h.rho < lower && cs.theta_ok(th_great)) return {5, true};  // Fig. 5(h)
  }
  return {5, false};
}

}  // namespace cdecom::paper::detail
