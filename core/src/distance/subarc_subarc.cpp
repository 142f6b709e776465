// Exact sub-arc–sub-arc backbone distance (motion-and-planning.md §4). Why the candidates suffice:
// a closest pair with both points interior has B's point at the nearest point of B's full circle
// to A(λ) (a point off B's axis has one local minimum on the circle; a point on the axis is
// equidistant from all of B, so B's end points attain it), hence λ is a critical point of the
// distance to B's circle; every other closest pair has an end point, found by point–sub-arc.
//
// Critical points, centre-free: in B's start frame (x outward, y binormal, z tangent) a point
// (a, b, c) has signed radial offset ρ = E/(1 + D), E = 2a + κ(a² + c²), D² = 1 + κE, and squared
// distance b² + ρ² to the circle. d/dλ = 0 ⇔ D·b·b' + ρ·S = 0 with S = a' + κ(a a' + c c'); times
// (1 + D), isolating D, squaring and dividing by E gives
//   G = κ(1 + κE)(b b')² + 2(1 + κE) b b' S + E S² = 0,
// whose roots contain all critical points (E = 0 too). With A(λ) = N(λ)/W(λ) and A' ∝ T(λ)/W²
// (T the quadratic hodograph numerator), G·W⁸ = Q·P·(κP + 2S̃) + Ẽ·S̃², degree 12, where
// P = β·T_y, S̃ = T_x·W + κ(α T_x + γ T_z), Ẽ = 2αW + κ(α² + γ²), Q = W² + κẼ.
#include "cdecom/distance/subarc_subarc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "cdecom/bvh/arm_bounds.h"
#include "cdecom/kinematics/stable_functions.h"
#include "cdecom/math/bernstein_roots.h"
#include "cdecom/math/binomials.h"
#include "subarc_point.h"

namespace cdecom {
namespace {

using detail::bezier_point;
using detail::norm1;

constexpr double kU = 0x1p-53;


// A Bernstein polynomial of degree N ≤ 12 with a running bound on the absolute rounding error of
// its coefficients (first-order forward analysis): per coefficient (Uniform = false), or one bound
// for all of them (Uniform = true; with a = max |c|), which costs a few scalar operations per
// product instead of one per term. Products of |terms| would overstate the error by many orders
// when the factors are themselves results of cancellation (near-coincident arcs: E, S ~ 1e-9 from
// O(1) terms), and hide the roots in the ambiguity band; both bounds here scale with the computed
// coefficients. The coefficients are the same in both modes, bit for bit. The degrees are template
// arguments so that the products unroll with their binomial factors as constants (the hot loop).
template <int N, bool Uniform>
struct Poly {
  double c[N + 1] = {};
  std::conditional_t<Uniform, double, double[N + 1]> e = {};
  double a = 0;  // Uniform: max |c|
};

// C(N, i)·C(M, j)/C(N+M, i+j), evaluated at compile time exactly as the run-time expression was.
// For each i + j = k they sum to 1 (Vandermonde), so |product coefficient| ≤ max|p|·max|q|.
template <int N, int M>
struct ProductFactors {
  double f[N + 1][M + 1] = {};
  constexpr ProductFactors() {
    for (int i = 0; i <= N; ++i)
      for (int j = 0; j <= M; ++j) f[i][j] = kBinomial.c[N][i] * kBinomial.c[M][j] / kBinomial.c[N + M][i + j];
  }
};

// One product term f·p_i·q_j into coefficient i + j, with (per coefficient) its propagated error
// and the |term| whose rounding the final pass bounds.
template <int N, int M, int R, bool U>
inline void add_term(Poly<R, U>& r, double* sum_abs, double f, const Poly<N, U>& p, int i, const Poly<M, U>& q,
                     int j) {
  const double t = f * p.c[i] * q.c[j];
  r.c[i + j] += t;
  if constexpr (!U) {
    sum_abs[i + j] += std::abs(t);
    r.e[i + j] += f * (std::abs(p.c[i]) * q.e[j] + p.e[i] * std::abs(q.c[j]) + p.e[i] * q.e[j]);
  }
}

inline double max_abs(const double* c, int n) {
  double a = 0;
  for (int k = 0; k <= n; ++k) a = std::max(a, std::abs(c[k]));
  return a;
}

// Rounding of f, of the two products and of the accumulation of ≤ 13 terms. Uniform: the factors'
// maxima bound every term sum (the factors sum to 1; one more u for their own rounding).
template <int N, int M, int R, bool U>
inline void finish_product(Poly<R, U>& r, const double* sum_abs, const Poly<N, U>& p, const Poly<M, U>& q) {
  if constexpr (U) {
    r.e = (1 + 4 * kU) * (p.a * q.e + p.e * q.a + p.e * q.e) + (R + 9) * kU * p.a * q.a;
    r.a = max_abs(r.c, R);
  } else {
    for (int k = 0; k <= R; ++k) r.e[k] = (1 + 4 * kU) * r.e[k] + (R + 8) * kU * sum_abs[k];
  }
}

template <int N, int M, bool U>
Poly<N + M, U> mul(const Poly<N, U>& p, const Poly<M, U>& q) {
  static constexpr ProductFactors<N, M> kF;
  Poly<N + M, U> r;
  double sum_abs[N + M + 1] = {};
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= M; ++j) add_term(r, sum_abs, kF.f[i][j], p, i, q, j);
  finish_product(r, sum_abs, p, q);
  return r;
}

// p², with each cross term i < j once, doubled (exactly): the same bound as mul(p, p), fewer terms.
template <int N, bool U>
Poly<2 * N, U> square(const Poly<N, U>& p) {
  static constexpr ProductFactors<N, N> kF;
  Poly<2 * N, U> r;
  double sum_abs[2 * N + 1] = {};
  for (int i = 0; i <= N; ++i)
    for (int j = i; j <= N; ++j) add_term(r, sum_abs, (i == j ? 1 : 2) * kF.f[i][j], p, i, p, j);
  finish_product(r, sum_abs, p, p);
  return r;
}

// s·p + t·q, both of the same degree; s and t exact.
template <int N, bool U>
Poly<N, U> lin(double s, const Poly<N, U>& p, double t, const Poly<N, U>& q) {
  Poly<N, U> r;
  for (int k = 0; k <= N; ++k) r.c[k] = s * p.c[k] + t * q.c[k];
  if constexpr (U) {
    r.e = (1 + 2 * kU) * (std::abs(s) * p.e + std::abs(t) * q.e) + 2 * kU * (std::abs(s) * p.a + std::abs(t) * q.a);
    r.a = max_abs(r.c, N);
  } else {
    for (int k = 0; k <= N; ++k)
      r.e[k] = (1 + 2 * kU) * (std::abs(s) * p.e[k] + std::abs(t) * q.e[k]) +
               2 * kU * (std::abs(s * p.c[k]) + std::abs(t * q.c[k]));
  }
  return r;
}

// Quadratic with coefficients wk·(axis·v_k); each dot product (of a difference) errs by ≤ 5u·Σ|terms|.
template <bool U>
Poly<2, U> quad(double c0, double c1, double c2, double m0, double m1, double m2) {
  Poly<2, U> r;
  r.c[0] = c0, r.c[1] = c1, r.c[2] = c2;
  if constexpr (U) {
    r.e = 5 * kU * std::max({m0, m1, m2});
    r.a = max_abs(r.c, 2);
  } else {
    r.e[0] = 5 * kU * m0, r.e[1] = 5 * kU * m1, r.e[2] = 5 * kU * m2;
  }
  return r;
}

inline double abs_dot(const Vec3& a, const Vec3& b) {
  return std::abs(a.x() * b.x()) + std::abs(a.y() * b.y()) + std::abs(a.z() * b.z());
}

// The ball on the chord [p, q] of an arc piece (it holds the piece for bends ≤ π), with slack for
// the rounding of the points and the norms, far below any distance that matters.
struct ChordBall {
  Vec3 centre;
  double radius;
};
inline ChordBall chord_ball(const Vec3& p, const Vec3& q) {
  return {0.5 * (p + q), 0.5 * (q - p).norm() * (1 + 1e-12) + 1e-15 * (norm1(p) + norm1(q))};
}

// The best pair so far. A point found inside its sub-arc gets σ = NaN, computed for the final pair
// only (sigma_on_circle, one atan) rather than for every candidate.
struct Best {
  SubArcSubArcResult r;
  Best() { r.distance = std::numeric_limits<double>::infinity(); }
  void offer(double d, double sa, double sb, const Vec3& pa, const Vec3& pb) {
    if (d < r.distance) r.distance = d, r.sigma_a = sa, r.sigma_b = sb, r.on_a = pa, r.on_b = pb;
  }
  // x on A (σ known or NaN) against B.
  void offer_a(const Vec3& x, double sigma_x, const detail::NearestOnSubArc& n) {
    offer(n.distance, sigma_x, n.interior ? kPending : n.end_sigma, x, n.on_arc);
  }
  void offer_b(const Vec3& y, double sigma_y, const detail::NearestOnSubArc& n) {
    offer(n.distance, n.interior ? kPending : n.end_sigma, sigma_y, n.on_arc, y);
  }
  const SubArcSubArcResult& finish(const SubArc& A, const SubArc& B) {
    if (std::isnan(r.sigma_a)) r.sigma_a = detail::sigma_on_circle(detail::arc_local(r.on_a, A), A);
    if (std::isnan(r.sigma_b)) r.sigma_b = detail::sigma_on_circle(detail::arc_local(r.on_b, B), B);
    return r;
  }
  static constexpr double kPending = std::numeric_limits<double>::quiet_NaN();
};

// Interior pairs: the roots of the critical-point polynomial of A against B's circle, each
// evaluated against B. Branch and bound in the subdivision: the piece A([λa, λb]) lies in its chord
// sphere (bends ≤ π) and B in the chord spheres qb of its four quarters, so where every such pair is
// farther apart than the best pair so far no critical point there can win, and the interval is
// dropped. The subdivision runs left to right; the roots it has emitted are evaluated at each step,
// so the best tightens as it goes. (Intervals are in the current restriction [lo, 1].) swapped: A
// and B are the caller's B and A, so the pairs are offered the other way round.
class InteriorSearch {
 public:
  InteriorSearch(const SubArc& A, const SubArc& B, const ChordBall* qb, bool swapped, Best& best)
      : A_(A), B_(B), quarters_b_(qb), swapped_(swapped), best_(best) {
    prune_.ctx = this;
    prune_.skip = [](void* p, double a, double b) { return static_cast<InteriorSearch*>(p)->skip(a, b); };
  }

  // The polynomial with one error bound for all its coefficients (most pairs): false when a sign
  // is ambiguous somewhere that matters, and then best is as it was.
  bool unambiguous(const double* c, double error) {
    const Best before = best_;
    BernsteinRoots roots;
    roots_ = &roots, evaluated_ = 0, lo_ = 0;
    if (bernstein_roots_unambiguous(c, error, roots, &prune_)) {
      evaluate_new();
      return true;
    }
    best_ = before;
    return false;
  }

  // The polynomial (c, m) with per-coefficient magnitudes, ambiguity included: a noise zone of a
  // near-double root (near-coincident arcs) can emit more than kBernsteinMaxRoots candidates; then
  // the rest of [0, 1] beyond the last one is isolated again, restricted by de Casteljau (error
  // bounds carried the same way, plus the split's rounding).
  void with_magnitudes(double* c, double* m) {
    lo_ = 0;
    for (int round = 0; round < 64; ++round) {  // lo_: the start of the current restriction
      BernsteinRoots roots;
      roots_ = &roots, evaluated_ = 0;
      bernstein_roots(c, m, 12, roots, &prune_);
      evaluate_new();
      if (!roots.truncated) return;
      const double t = roots.root[roots.count - 1];
      if (!(t < 1)) return;
      // In-place de Casteljau at t leaves the right part's coefficients in c (c[j] = b^{12−j}_j).
      double cmax = 0;
      for (int k = 0; k <= 12; ++k) cmax = std::max(cmax, std::abs(c[k]));
      for (int r = 1; r <= 12; ++r)
        for (int k = 0; k <= 12 - r; ++k) {
          c[k] = (1 - t) * c[k] + t * c[k + 1];
          m[k] = (1 - t) * m[k] + t * m[k + 1];
        }
      for (int k = 0; k <= 12; ++k) m[k] += 24 * kU * cmax / (32 * kU);
      lo_ = lo_ + (1 - lo_) * t;
    }
    best_.r.truncated = true;
  }

 private:
  void evaluate_new() {
    for (; evaluated_ < roots_->count; ++evaluated_) {
      const double lam = lo_ + (1 - lo_) * roots_->root[evaluated_];
      const Vec3 x = bezier_point(A_, lam);
      const detail::NearestOnSubArc n = detail::nearest_on_subarc(x, B_);
      if (swapped_)
        best_.offer_b(x, Best::kPending, n);
      else
        best_.offer_a(x, Best::kPending, n);
    }
  }

  bool skip(double a, double b) {
    evaluate_new();
    const ChordBall piece = chord_ball(bezier_point(A_, lo_ + (1 - lo_) * a), bezier_point(A_, lo_ + (1 - lo_) * b));
    for (int q = 0; q < 4; ++q) {
      const ChordBall& qb = quarters_b_[q];
      if ((piece.centre - qb.centre).norm() - piece.radius - qb.radius <= best_.r.distance) return false;
    }
    return true;
  }

  const SubArc& A_;
  const SubArc& B_;
  const ChordBall* quarters_b_;
  bool swapped_;
  Best& best_;
  BernsteinPrune prune_;
  const BernsteinRoots* roots_ = nullptr;
  int evaluated_ = 0;
  double lo_ = 0;
};

// A slab of width d between the arcs, for the best pair (p, q) so far: with n = (p − q)/|p − q|,
// |x − y| ≥ n·(x − y) = |p − q| + n·(x − p) − n·(y − q) for all x on A, y on B. When the
// supports min_A n·(x − p) and max_B n·(y − q) are 0 (to within their rounding), no pair is closer
// than the best one and no interior search is needed. Most pairs whose closest points include an
// end are decided so, at the cost of two supports instead of the degree-12 polynomial.
bool slab_separates(const SubArc& A, const SubArc& B, const SubArcSubArcResult& best) {
  const Vec3 diff = best.on_a - best.on_b;
  const double len = diff.norm();  // any unit n gives a bound: normalised by its own length
  if (!(len > 0)) return false;
  const Vec3 n = diff / len;
  const double lower = len - subarc_support(A, -n, best.on_a) - subarc_support(B, n, best.on_b);
  // Each support rounds by a few u of the arc's extent (its terms are differences from p or q).
  return lower >= best.distance - 16 * kU * (A.len + B.len + best.distance);
}

// Distance from p to the full circle of `arc` (its line when κ = 0): √(b² + ρ²) in the start frame.
double distance_to_circle(const Vec3& p, const SubArc& arc) {
  const detail::ArcLocal q = detail::arc_local(p, arc);
  const double rho = detail::radial_offset(q, arc.kappa);
  return std::sqrt(q.b * q.b + rho * rho);
}

}  // namespace

double subarc_sigma_of_lambda(const SubArc& arc, double lambda) {
  // λ = ½(1 + tan(x)/tan(y)) with x = κ(2σ − ℓ)/4, y = κℓ/4 (subarc_triangle.cpp), solved for σ
  // with tanc/atanc so that κ = 0 gives σ = λℓ.
  const double t = 2 * lambda - 1, y = 0.25 * arc.kappa * arc.len;
  const double ty = y * tanc(y);
  const double s = 0.5 * arc.len * (1 + t * tanc(y) * atanc(t * ty));
  return std::clamp(s, 0.0, arc.len);
}

namespace {

// G of the header comment, in either error mode.
template <bool U>
Poly<12, U> critical_poly(const SubArc& A, const SubArc& B) {
  const Vec3 o = B.f0.translation();
  const Vec3 X = B.f0.linear().col(0), Y = B.f0.linear().col(1), Z = B.f0.linear().col(2);
  const double k = B.kappa, w = A.omega;
  const Vec3 P[3] = {A.B0 - o, A.B1 - o, A.B2 - o};
  const double wt[3] = {1, w, 1};
  const Vec3 tau[3] = {w * (A.B1 - A.B0), 0.5 * (A.B2 - A.B0), w * (A.B2 - A.B1)};
  const auto comp = [&](const Vec3& axis, const Vec3* v, const double* wk) {
    return quad<U>(wk[0] * axis.dot(v[0]), wk[1] * axis.dot(v[1]), wk[2] * axis.dot(v[2]),
                   wk[0] * abs_dot(axis, v[0]), wk[1] * abs_dot(axis, v[1]), wk[2] * abs_dot(axis, v[2]));
  };
  const double one[3] = {1, 1, 1};
  const Poly<2, U> al = comp(X, P, wt), be = comp(Y, P, wt), ga = comp(Z, P, wt);
  const Poly<2, U> tx = comp(X, tau, one), ty = comp(Y, tau, one), tz = comp(Z, tau, one);
  const Poly<2, U> W = quad<U>(1, w, 1, 0, 0, 0);                                     // exact weights
  const Poly<4, U> Pp = mul(be, ty);                                                  // b·b'
  const Poly<4, U> St = lin(1.0, mul(tx, W), k, lin(1.0, mul(al, tx), 1.0, mul(ga, tz)));  // S
  const Poly<4, U> Et = lin(2.0, mul(al, W), k, lin(1.0, square(al), 1.0, square(ga)));  // E
  const Poly<4, U> Q = lin(1.0, square(W), k, Et);                                     // 1 + κE
  return lin(1.0, mul(mul(Q, Pp), lin(k, Pp, 2.0, St)), 1.0, mul(Et, square(St)));
}

}  // namespace

void subarc_circle_critical_poly(const SubArc& A, const SubArc& B, double coeff[13], double magnitude[13]) {
  const Poly<12, false> G = critical_poly<false>(A, B);
  // bernstein_roots treats |c| ≤ 32u·magnitude as sign-ambiguous: pass twice the error bound.
  for (int i = 0; i <= 12; ++i) coeff[i] = G.c[i], magnitude[i] = 2 * G.e[i] / (32 * kU);
}

SubArcSubArcResult distance_subarc_subarc(const SubArc& A, const SubArc& B) {
  Best best;
  // End points against the other sub-arc (exact, §2).
  {
    best.offer_a(A.B0, 0, detail::nearest_on_subarc(A.B0, B));
    best.offer_a(A.B2, A.len, detail::nearest_on_subarc(A.B2, B));
    best.offer_b(B.B0, 0, detail::nearest_on_subarc(B.B0, A));
    best.offer_b(B.B2, B.len, detail::nearest_on_subarc(B.B2, A));
  }
  if (best.r.distance == 0) return best.finish(A, B);
  // Each backbone lies in its chord sphere (bends ≤ π, §4.5): no interior pair can be closer.
  const double ra = 0.5 * (A.B2 - A.B0).norm(), rb = 0.5 * (B.B2 - B.B0).norm();
  const double dm = (0.5 * (A.B0 + A.B2) - 0.5 * (B.B0 + B.B2)).norm();
  if (dm - ra - rb >= best.r.distance) return best.finish(A, B);
  // The same with the chord spheres of both quarters (16 pairs), before the degree-12 polynomial.
  ChordBall qa[4], qb[4];
  const auto quarters = [](const SubArc& arc, ChordBall* out) {
    Vec3 prev = arc.B0;
    for (int q = 0; q < 4; ++q) {
      const Vec3 next = q == 3 ? arc.B2 : bezier_point(arc, 0.25 * (q + 1));
      out[q] = chord_ball(prev, next);
      prev = next;
    }
  };
  quarters(A, qa);
  quarters(B, qb);
  bool may_win = false;
  for (int i = 0; i < 4 && !may_win; ++i)
    for (int j = 0; j < 4 && !may_win; ++j)
      may_win = (qa[i].centre - qb[j].centre).norm() - qa[i].radius - qb[j].radius < best.r.distance;
  if (!may_win || slab_separates(A, B, best.r)) return best.finish(A, B);

  // When an end of A lies on B's circle (adjacent sections at their joint: the joint is on both
  // circles) the polynomial has a multiple root there, which the isolation follows to its depth
  // limit. The critical points of B against A's circle are as complete a set (the argument above
  // with the roles exchanged), so the arc whose ends are farther from the other's circle is taken
  // as A; either choice is exact, this one only avoids the ill-conditioned end.
  const double ends_a = std::min(distance_to_circle(A.B0, B), distance_to_circle(A.B2, B));
  const double ends_b = std::min(distance_to_circle(B.B0, A), distance_to_circle(B.B2, A));
  const bool swapped = ends_b > ends_a;
  const SubArc& a = swapped ? B : A;
  const SubArc& b = swapped ? A : B;
  InteriorSearch search(a, b, swapped ? qa : qb, swapped, best);
  // One error bound for all coefficients first (a few scalar operations per product); only where
  // that leaves a sign ambiguous are the per-coefficient bounds computed (the same coefficients).
  const Poly<12, true> G = critical_poly<true>(a, b);
  if (search.unambiguous(G.c, 2 * G.e)) return best.finish(A, B);
  double c[13], m[13];
  subarc_circle_critical_poly(a, b, c, m);
  search.with_magnitudes(c, m);
  return best.finish(A, B);
}

}  // namespace cdecom
