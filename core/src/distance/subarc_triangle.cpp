// Exact distance between a sub-arc backbone and a triangle: the candidate set (A)–(E) of design
// note §4.1, one Bernstein root routine (§4.2), degenerate cases per §4.3. Every candidate is the
// distance between an actual arc point and an actual triangle point, so the minimum is exact as
// long as no critical point is missed (completeness argument of §4.1). No heap allocation.
#include "cdecom/distance/subarc_triangle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cdecom/distance/segment_triangle.h"
#include "cdecom/kinematics/stable_functions.h"
#include "cdecom/math/bernstein_roots.h"
#include "subarc_point.h"
#include "triangle_closest.h"

namespace cdecom {
namespace {

using detail::bezier_point;
using detail::norm1;

constexpr double kUnitRoundoff = 0x1p-53;

// Bézier parameter of the point at arc length σ. The rational parametrisation is stereographic,
// tan((φ−α)/2) = (2λ−1)·tan(α/2) with α = θℓ/2; written with tanc so κ = 0 gives λ = σ/ℓ.
inline double lambda_of_sigma(const SubArc& arc, double sigma) {
  if (!(arc.len > 0)) return 0;
  const double x = 0.25 * arc.kappa * (2 * sigma - arc.len), y = 0.25 * arc.kappa * arc.len;
  return std::clamp(0.5 * (1 + (2 * sigma / arc.len - 1) * tanc(x) / tanc(y)), 0.0, 1.0);
}

inline double abs_dot(const Vec3& a, const Vec3& b) {
  return std::abs(a.x() * b.x()) + std::abs(a.y() * b.y()) + std::abs(a.z() * b.z());
}

struct Best {
  double d = std::numeric_limits<double>::infinity();
  double lambda = 0;
  Vec3 on_arc = Vec3::Zero(), on_triangle = Vec3::Zero();
  // A vertex candidate's λ needs σ (an atan) and λ(σ) (two tans): taken only if it is the answer.
  bool vertex_pending = false;
  detail::NearestOnSubArc vertex;

  void offer(double dist, double lam, const Vec3& x, const Vec3& y) {
    if (dist < d) d = dist, lambda = lam, on_arc = x, on_triangle = y, vertex_pending = false;
  }
  void offer_vertex(const detail::NearestOnSubArc& n, const Vec3& v) {
    if (n.distance < d) d = n.distance, on_arc = n.on_arc, on_triangle = v, vertex = n, vertex_pending = true;
  }
  double lambda_of(const SubArc& arc) const {
    if (!vertex_pending) return lambda;
    return lambda_of_sigma(arc, vertex.interior ? detail::sigma_on_circle(vertex.q, arc) : vertex.end_sigma);
  }
};

// Lower bound on the distance from the sub-arc to a point set at distance dist_m from the chord
// midpoint M: the arc lies in the ball (M, ρ) for bends ≤ π (§4.5 "Sub-arc sphere").
inline bool cannot_improve(double dist_m, double rho, double best) { return dist_m - rho > best; }

// Which features' Voronoi regions the control triangle B0 B1 B2 misses. With edge i from V_i to
// V_{i+1} (E_i = V_{i+1} − V_i) and s = (x − V_i)·E_i: edge i's region lies in 0 ≤ s ≤ |E_i|² and
// on the outer side of the edge's plane normal to the triangle; vertex V_j's region has
// s_{j−1} ≥ |E_{j−1}|² and s_j ≤ 0; the face's region is the prism over the triangle. Margins:
// the dot products err by a few u·|B_k − V_i|·|E_i| (tol); through the unit normal, whose
// direction errs by u·diam²/(2·area) (triangle_normal.h), the in-plane normals' tests by that much more.
struct FeatureRegions {
  int skip_edge = 0, skip_vertex = 0;  // bit i: edge i, vertex i
  int skip_face = 0;
  const Vec3* B[3];
  const Vec3* V[3];
  Vec3 E[3];     // E_i = V_{i+1} − V_i, bit for bit what (E) would form
  double EE[3];  // |E_i|²
  double tol;

  // The triangle's corners and edges are the closest-point set-up's (ca = −ac, exactly).
  FeatureRegions(const SubArc& arc, const detail::ClosestPointSetup& tri)
      : B{&arc.B0, &arc.B1, &arc.B2}, V{&tri.a, &tri.b, &tri.c}, E{tri.ab, tri.bc, -tri.ac} {
    double lb = 0, le = 0;
    for (int k = 0; k < 3; ++k) lb = std::max(lb, norm1(*B[k] - *V[0])), le = std::max(le, norm1(E[k]));
    tol = 16 * kUnitRoundoff * (lb + le) * le;
    // Flags as bits and & rather than branches: they vary unpredictably from pair to pair, and
    // mispredicted branches cost this kernel more time than its arithmetic.
    int below_end[3], above_start[3];
    for (int i = 0; i < 3; ++i) {
      const double ee = EE[i] = E[i].squaredNorm();
      int before = 1, beyond = 1, short_of_end = 1, past_start = 1;
      for (int k = 0; k < 3; ++k) {
        const double s = (*B[k] - *V[i]).dot(E[i]);
        before &= s < -tol, past_start &= s > tol;
        beyond &= s > ee + tol, short_of_end &= s < ee - tol;
      }
      // A point edge (ee = 0) has no interior: it is a vertex, covered by (D).
      skip_edge |= (before | beyond | !(ee > 0)) << i;
      below_end[i] = short_of_end, above_start[i] = past_start;
    }
    for (int j = 0; j < 3; ++j) skip_vertex |= (below_end[(j + 2) % 3] | above_start[j]) << j;
  }

  // The in-plane tests, for a triangle with a reliable unit normal n; ratio = diam²/(2·area).
  void restrict_to_plane(const Vec3& n, double ratio) {
    const double tol_q = 4 * tol * (1 + ratio);
    for (int i = 0; i < 3; ++i) {
      const Vec3 out = E[i].cross(n);  // outward for the orientation of n
      int inner = 1, outer = 1;
      for (int k = 0; k < 3; ++k) {
        const double q = (*B[k] - *V[i]).dot(out);
        inner &= q < -tol_q, outer &= q > tol_q;
      }
      skip_edge |= inner << i;
      skip_face |= outer;
    }
  }
};

}  // namespace


SubArcTriangleResult distance_subarc_triangle(const SubArc& arc, const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                              double upper, bool first_below) {
  const Vec3* V[3] = {&v0, &v1, &v2};
  const double w = arc.omega;
  const Vec3 M = 0.5 * (arc.B0 + arc.B2);
  const double rho = 0.5 * (arc.B2 - arc.B0).norm();

  // Starting from just above the cut, every candidate ≤ upper is still offered in order, so the
  // minimum (when ≤ upper) and its tie-break are unchanged; larger ones are only skipped earlier.
  // (Any start above upper does: a candidate between upper and the start is reported as > upper
  // unless a smaller one replaces it. upper ≥ 0 here; no libm call on this path.)
  Best best;
  best.d = upper < std::numeric_limits<double>::infinity() ? upper * (1 + 0x1p-50) + 0x1p-1000 : upper;
  const auto result = [&]() {
    SubArcTriangleResult r;
    r.distance = best.d <= upper ? best.d : std::numeric_limits<double>::infinity();
    r.lambda = best.lambda_of(arc);
    r.on_arc = best.on_arc;
    r.on_triangle = best.on_triangle;
    return r;
  };
  const auto decided = [&]() { return first_below && best.d <= upper; };

  // (C) Arc endpoints against the triangle (point–segment for zero-area triangles, §4.3).
  const detail::ClosestPointSetup tri(v0, v1, v2);
  {
    const Vec3 q0 = tri.closest(arc.B0);
    best.offer((arc.B0 - q0).norm(), 0.0, arc.B0, q0);
    const Vec3 q2 = tri.closest(arc.B2);
    best.offer((arc.B2 - q2).norm(), 1.0, arc.B2, q2);
  }
  if (decided()) return result();

  // Triangle plane; zero-area triangles (area < 64u·diam², §4.3) skip (A) and (B).
  const Vec3 &e01 = tri.ab, &e12 = tri.bc, &nn = tri.n;
  const double area2 = std::sqrt(tri.nn);
  const double diam2 = tri.diam2;
  const Vec3 tau[3] = {w * (arc.B1 - arc.B0), 0.5 * (arc.B2 - arc.B0), w * (arc.B2 - arc.B1)};

  // Feature regions (§4.1 completeness): the minimum's triangle point is on a face, an edge or a
  // vertex whose Voronoi region holds its arc point, and the arc lies in its control triangle
  // B0 B1 B2 (ω > 0). A feature whose region that triangle misses by more than rounding holds no
  // minimum, so its candidates, all ≥ the minimum, are skipped; the minimum's are all kept.
  FeatureRegions regions(arc, tri);

  if (area2 > 128 * kUnitRoundoff * diam2) {
    const Vec3 n = nn / area2;
    regions.restrict_to_plane(n, diam2 / area2);
    // Plain barycentric signs (§4.2): a misclassification next to an edge is covered by (E).
    const auto inside = [&](const Vec3& x) {
      return n.dot(e01.cross(x - v0)) >= 0 && n.dot(e12.cross(x - v1)) >= 0 &&
             n.dot((v0 - v2).cross(x - v2)) >= 0;
    };
    // The arc point at a root, its height above the plane and its foot in the plane.
    struct Foot {
      Vec3 x, f;
      double eta;
    };
    const auto foot = [&](double lam) {
      Foot p;
      p.x = bezier_point(arc, lam);
      p.eta = n.dot(p.x - v0);
      p.f = p.x - p.eta * n;
      return p;
    };
    const Vec3 d[3] = {arc.B0 - v0, arc.B1 - v0, arc.B2 - v0};
    const double h[3] = {n.dot(d[0]), n.dot(d[1]), n.dot(d[2])};

    // (A) Crossing: roots of the height numerator H with coefficients (h0, ωh1, h2).
    const bool one_side = ((h[0] > 0) & (h[1] > 0) & (h[2] > 0)) | ((h[0] < 0) & (h[1] < 0) & (h[2] < 0));
    if (!one_side && !regions.skip_face) {
      const double c[3] = {h[0], w * h[1], h[2]};
      const double m[3] = {abs_dot(n, d[0]), w * abs_dot(n, d[1]), abs_dot(n, d[2])};
      BernsteinRoots roots;
      bernstein_roots(c, m, 2, roots);
      for (int k = 0; k < roots.count; ++k) {
        const Foot p = foot(roots.root[k]);
        if (!inside(p.f)) continue;
        // A height at rounding level is a crossing: exact answer 0, nothing can be smaller.
        if (std::abs(p.eta) <= 64 * kUnitRoundoff * (norm1(p.x) + norm1(v0))) {
          SubArcTriangleResult r;
          r.distance = 0;
          r.lambda = roots.root[k];
          r.on_arc = p.x;
          r.on_triangle = p.f;
          return r;
        }
        best.offer(std::abs(p.eta), roots.root[k], p.x, p.f);
      }
    }
    if (decided()) return result();

    // (B) Tangent parallel to the plane with the foot inside T. On one side of the plane every
    // height is a convex combination of h0, h1, h2, so min|h_k| bounds these candidates.
    const double hmin = std::min({std::abs(h[0]), std::abs(h[1]), std::abs(h[2])});
    if (!(one_side && hmin > best.d) && !regions.skip_face) {
      const double c[3] = {n.dot(tau[0]), n.dot(tau[1]), n.dot(tau[2])};
      const double m[3] = {abs_dot(n, tau[0]), abs_dot(n, tau[1]), abs_dot(n, tau[2])};
      BernsteinRoots roots;
      bernstein_roots(c, m, 2, roots);
      for (int k = 0; k < roots.count; ++k) {
        const Foot p = foot(roots.root[k]);
        if (inside(p.f)) best.offer(std::abs(p.eta), roots.root[k], p.x, p.f);
      }
    }
    if (decided()) return result();
  }

  // (D) Triangle vertices against the arc (interior and ends), §2 formula. The loop runs over the
  // set bits of the vertices not skipped (one branch a vertex taken, not two).
  for (unsigned todo = ~regions.skip_vertex & 7u; todo; todo &= todo - 1) {
    const int j = __builtin_ctz(todo);
    const Vec3* v = V[j];
    if (cannot_improve((*v - M).norm(), rho, best.d)) continue;
    best.offer_vertex(detail::nearest_on_subarc(*v, arc), *v);
    if (decided()) return result();
  }

  // (E) Edge interiors against the arc interior: the Bernstein quartic G = M·T̃.
  const double t1[3] = {norm1(tau[0]), norm1(tau[1]), norm1(tau[2])};
  for (unsigned todo = ~regions.skip_edge & 7u; todo; todo &= todo - 1) {
    const int i = __builtin_ctz(todo);
    const Vec3& a = *V[i];
    const Vec3& b = *V[(i + 1) % 3];
    const Vec3& e = regions.E[i];  // b − a (a − c = −(c − a) exactly for the third)
    const double ee = regions.EE[i];
    if (cannot_improve(distance_point_segment(M, a, b), rho, best.d)) continue;
    const Vec3 P[3] = {arc.B0 - a, arc.B1 - a, arc.B2 - a};
    const auto project = [&](const Vec3& v) { return Vec3(v - (e.dot(v) / ee) * e); };
    const Vec3 m0 = project(P[0]), m1 = w * project(P[1]), m2 = project(P[2]);
    const double g[5] = {m0.dot(tau[0]), 0.5 * (m0.dot(tau[1]) + m1.dot(tau[0])),
                         (m0.dot(tau[2]) + 4 * m1.dot(tau[1]) + m2.dot(tau[0])) / 6,
                         0.5 * (m1.dot(tau[2]) + m2.dot(tau[1])), m2.dot(tau[2])};
    // Error scale: Π(B_k − Va) errs relative to |B_k − Va|, not to its (possibly tiny) result.
    const double mu[3] = {norm1(P[0]), w * norm1(P[1]), norm1(P[2])};
    const double mg[5] = {mu[0] * t1[0], 0.5 * (mu[0] * t1[1] + mu[1] * t1[0]),
                          (mu[0] * t1[2] + 4 * mu[1] * t1[1] + mu[2] * t1[0]) / 6,
                          0.5 * (mu[1] * t1[2] + mu[2] * t1[1]), mu[2] * t1[2]};
    BernsteinRoots roots;
    bernstein_roots(g, mg, 4, roots);
    for (int k = 0; k < roots.count; ++k) {
      const Vec3 x = bezier_point(arc, roots.root[k]);
      const double t = std::clamp(e.dot(x - a) / ee, 0.0, 1.0);
      const Vec3 y = a + t * e;
      best.offer((x - y).norm(), roots.root[k], x, y);
    }
    if (decided()) return result();
  }
  return result();
}

}  // namespace cdecom
