// Bernstein root isolation on [0, 1] (design note §4.2): Descartes' rule for Bernstein form,
// de Casteljau subdivision to depth 50, safeguarded Halley refinement to |Δλ| ≤ 2^-50.
#include "cdecom/math/bernstein_roots.h"
#include "cdecom/math/binomials.h"

#include <algorithm>
#include <cmath>

namespace cdecom {
namespace {

constexpr double kUnitRoundoff = 0x1p-53;
constexpr double kAmbiguity = 32 * kUnitRoundoff;  // §4.2 ε_c = 32u·Σ|terms|
constexpr int kMaxDepth = 50;
constexpr double kRootTol = 0x1p-50;

// Subdivision forced only by sign-ambiguous coefficients stops here and emits {a, mid, b}: below
// this width the interval lies in the noise zone of a (near-)multiple root, and going on to depth
// 50 would only emit one candidate per level along the zone's boundary.
constexpr int kMaxAmbiguousDepth = 40;
// Candidates closer than this are duplicates (shared interval ends).
constexpr double kMergeTol = 0x1p-50;

// Coefficients of one sub-interval (v[0]) and, for K = 2, their error magnitudes (v[1]), both
// carried through subdivision.
template <int D, int K = 2>
struct Poly {
  double v[K][D + 1];
  double extra = 0;  // rounding accumulated by the subdivisions themselves (absolute)
};

void emit(BernsteinRoots& out, double x) {
  if (out.count > 0 && x - out.root[out.count - 1] <= kMergeTol) return;  // shared interval end
  if (out.count == kBernsteinMaxRoots) {
    out.truncated = true;
    return;
  }
  out.root[out.count++] = x;
}

// One polynomial's values and Halley steps in O(D) (de Casteljau costs O(D²)), by Horner in t on
// the homogeneous form p(t) = Σ C(D,k)·c_k·t^k·v^(D−k), v = 1 − t, and likewise p' and p'' from the
// coefficients' first and second differences. Every term is a product of numbers ≤ 1 with the
// Bernstein term, so the rounding, relative to Σ|c_k|·B_k(t), is that of de Casteljau's up to a
// small factor. Only the step's own division is left on the iteration's dependency chain: the
// former form, Horner in s = t/(1 − t), divided before its first step (the kernel 0.62 → 0.55 µs).
template <int D>
struct HalleySteps {
  double b[D + 1], e[D], f[D > 1 ? D - 1 : 1];  // p, p', p'': binomials and D·(D−1) folded in
  explicit HalleySteps(const double* c) {
    for (int k = 0; k <= D; ++k) b[k] = kBinomial.c[D][k] * c[k];
    for (int k = 0; k < D; ++k) e[k] = D * kBinomial.c[D - 1][k] * (c[k + 1] - c[k]);
    if constexpr (D > 1)
      for (int k = 0; k < D - 1; ++k) f[k] = D * (D - 1) * kBinomial.c[D - 2][k] * (c[k + 2] - 2 * c[k + 1] + c[k]);
  }
  // p(t) (its sign: 0 when it rounds to 0), and the Halley step p·p' / (p'² − p·p''/2) in `step`.
  double at(double t, double& step) const {
    double vp[D + 1];
    powers(t, vp);
    const double p = horner<D>(b, t, vp), dp = horner<D - 1>(e, t, vp);
    double d2p = 0;
    if constexpr (D > 1) d2p = horner<D - 2>(f, t, vp);
    step = p * dp / (dp * dp - 0.5 * p * d2p);
    return p;
  }
  double value(double t) const {
    double vp[D + 1];
    powers(t, vp);
    return horner<D>(b, t, vp);
  }

 private:
  static void powers(double t, double* vp) {  // vp[k] = (1 − t)^k
    const double v = 1 - t;
    vp[0] = 1;
    for (int k = 1; k <= D; ++k) vp[k] = vp[k - 1] * v;
  }
  // Σ_k a_k·t^k·(1 − t)^(N−k), Horner in t.
  template <int N>
  static double horner(const double* a, double t, const double* vp) {
    double r = a[N];
    for (int k = N - 1; k >= 0; --k) r = r * t + a[k] * vp[N - k];
    return r;
  }
};

// Split p on [0,1] at 1/2 into left and right halves (de Casteljau), each of its K arrays alike.
template <int D, int K>
void split(const Poly<D, K>& p, Poly<D, K>& left, Poly<D, K>& right) {
  // Each averaging pass errs by ≤ u·|value|; errors already present are only averaged.
  double cmax = 0;
  for (int k = 0; k <= D; ++k) cmax = std::max(cmax, std::abs(p.v[0][k]));
  left.extra = right.extra = p.extra + D * kUnitRoundoff * cmax;
  for (int a = 0; a < K; ++a) {
    double c[D + 1];
    for (int k = 0; k <= D; ++k) c[k] = p.v[a][k];
    left.v[a][0] = c[0];
    right.v[a][D] = c[D];
    for (int r = 1; r <= D; ++r) {
      for (int k = 0; k <= D - r; ++k) c[k] = 0.5 * (c[k] + c[k + 1]);
      left.v[a][r] = c[0];
      right.v[a][D - r] = c[D - r];
    }
  }
}

// After a Halley step below this (local parameter) the next iterate is within about K·2^-51 of the
// root (cubic convergence; K, a ratio of derivatives, is rarely far above 1). Where it is, the
// probes below miss and the iteration simply goes on; earlier probes (2^-10 … 2^-14) missed more
// often than they saved.
constexpr double kProbeStep = 0x1p-17;

// Exactly one simple root between f(0) = c_0 and f(1) = c_D of opposite signs: Halley's method
// kept inside the bracket (design note §4.2 names bisection or Illinois; Halley converges
// cubically, and the bracket still ends ≤ 2^-50 wide). It starts where the control polygon
// crosses zero. A step that would leave the bracket, or would not halve the step before it,
// bisects instead. Only signs move the bracket, so the answer's guarantee never rests on a
// convergence estimate; the estimates only decide where to look.
template <int D>
double refine(const double* c, double a, double b) {
  const HalleySteps<D> halley(c);
  double lo = 0, hi = 1, flo = c[0];
  const double tol = kRootTol / (b - a);  // in the local parameter
  double x = 0.5;
  for (int k = 0; k < D; ++k)
    if ((c[k] < 0) != (c[k + 1] < 0)) {
      x = (k + c[k] / (c[k] - c[k + 1])) / D;
      break;
    }
  if (!(x > lo && x < hi)) x = 0.5;
  double last_step = 1;
  for (int it = 0; it < 200; ++it) {
    double step;
    const double fx = halley.at(x, step);
    if (fx == 0) return a + x * (b - a);
    const bool below = (fx < 0) == (flo < 0);  // x is on lo's side: selects, not branches
    lo = below ? x : lo, flo = below ? fx : flo, hi = below ? hi : x;
    if (!(hi - lo > tol)) break;
    // Once the step is small the next iterate is all but the root: two values 0.45·tol either
    // side of it, independent of each other, close the bracket in one evaluation's time instead
    // of a further step and an overshoot. When they do not, they still narrow it.
    if (std::abs(step) < kProbeStep) {
      const double y = x - step, y0 = y - 0.45 * tol, y1 = y + 0.45 * tol;
      if (y0 > lo && y1 < hi) {
        const double f0 = halley.value(y0), f1 = halley.value(y1);
        if (f0 == 0) return a + y0 * (b - a);
        if (f1 == 0) return a + y1 * (b - a);
        if ((f0 < 0) != (flo < 0))
          hi = y0;  // the root is below y0 (one root in the interval: f1 is then on hi's side too)
        else if ((f1 < 0) != (flo < 0))
          lo = y0, flo = f0, hi = y1;
        else
          lo = y1, flo = f1;
        if (!(hi - lo > tol)) break;
      }
    }
    // Halley converges from one side and leaves the bracket's far end behind: once the step is
    // below the tolerance, aim a little past the root so the next value brackets it from there.
    if (std::abs(step) < tol) step += std::copysign(0.5 * tol, step);
    double next = x - step;
    if (!(next > lo && next < hi) || !(std::abs(step) <= 0.5 * last_step)) {  // also df = 0 (inf or nan)
      next = 0.5 * (lo + hi);
      step = x - next;
    }
    last_step = std::abs(step);
    x = next;
  }
  return a + 0.5 * (lo + hi) * (b - a);
}

template <int D>
void isolate(const Poly<D, 2>& p, double a, double b, int depth, BernsteinRoots& out, const BernsteinPrune* prune) {
  if (prune && prune->skip(prune->ctx, a, b)) return;
  bool amb[D + 1];
  int n_amb = 0;
  for (int k = 0; k <= D; ++k) {
    amb[k] = std::abs(p.v[0][k]) <= kAmbiguity * p.v[1][k] + p.extra;
    n_amb += amb[k];
  }
  if (n_amb == D + 1) {  // indistinguishable from zero on the whole interval (§4.2)
    emit(out, a);
    emit(out, 0.5 * (a + b));
    emit(out, b);
    return;
  }
  // An ambiguous end coefficient is the polynomial's value there: the end is a candidate. It is
  // then left out of the sign count, since any root it hides lies where |p| is at noise level
  // (interpretation of §4.2; it avoids subdividing to depth 50 at roots on split points).
  if (amb[0]) emit(out, a);
  bool interior_amb = false;
  for (int k = 1; k < D; ++k) interior_amb |= amb[k];
  int variations = 0, last = 0;
  for (int k = 0; k <= D; ++k) {
    if (amb[k]) continue;
    const int s = p.v[0][k] > 0 ? 1 : -1;
    if (last != 0 && s != last) ++variations;
    last = s;
  }
  if (!interior_amb && variations == 0) {
    if (amb[D]) emit(out, b);
    return;
  }
  if (n_amb == 0 && variations == 1) {  // exactly one root, bracketed by c_0 and c_D
    emit(out, refine<D>(p.v[0], a, b));
    return;
  }
  const double mid = 0.5 * (a + b);
  const bool stop_ambiguous = n_amb > 0 && depth >= kMaxAmbiguousDepth;
  if (stop_ambiguous) {
    emit(out, a);
    emit(out, mid);
  } else if (depth >= kMaxDepth) {
    emit(out, mid);
  } else {
    Poly<D, 2> left, right;
    split(p, left, right);
    isolate<D>(left, a, mid, depth + 1, out, prune);
    isolate<D>(right, mid, b, depth + 1, out, prune);
  }
  if (amb[D] || stop_ambiguous) emit(out, b);
}

// isolate() for a polynomial with one error bound for every coefficient, as long as no sign is
// ambiguous: then the magnitudes need no carrying, and the subdivision, the candidates and the
// calls to prune are those isolate() makes with any per-coefficient bounds below `error` (it would
// find no ambiguity either; it also asks prune where the signs show no root, which changes nothing).
// False at the first ambiguous interval that prune does not skip.
template <int D>
bool isolate_unambiguous(const Poly<D, 1>& p, double error, double a, double b, int depth, BernsteinRoots& out,
                         const BernsteinPrune* prune) {
  const double* c = p.v[0];
  const double tol = error + p.extra;
  bool ambiguous = false;
  int variations = 0;
  for (int k = 0; k <= D; ++k) {
    ambiguous |= std::abs(c[k]) <= tol;
    variations += k > 0 && (c[k] > 0) != (c[k - 1] > 0);
  }
  if (!ambiguous && variations == 0) return true;
  if (prune && prune->skip(prune->ctx, a, b)) return true;
  if (ambiguous) return false;
  if (variations == 1) {
    emit(out, refine<D>(c, a, b));
    return true;
  }
  const double mid = 0.5 * (a + b);
  if (depth >= kMaxDepth) {
    emit(out, mid);
    return true;
  }
  Poly<D, 1> left, right;
  split(p, left, right);
  return isolate_unambiguous<D>(left, error, a, mid, depth + 1, out, prune) &&
         isolate_unambiguous<D>(right, error, mid, b, depth + 1, out, prune);
}

template <int D>
void roots_of_degree(const double* coeff, const double* magnitude, BernsteinRoots& out, const BernsteinPrune* prune) {
  Poly<D, 2> p;
  for (int k = 0; k <= D; ++k) {
    p.v[0][k] = coeff[k];
    p.v[1][k] = magnitude ? magnitude[k] : std::abs(coeff[k]);
  }
  isolate<D>(p, 0.0, 1.0, 0, out, prune && prune->skip ? prune : nullptr);
}

}  // namespace

double bernstein_eval(const double* coeff, int degree, double t) {
  double c[kBernsteinMaxDegree + 1];  // de Casteljau on a copy
  for (int k = 0; k <= degree; ++k) c[k] = coeff[k];
  for (int r = 1; r <= degree; ++r)
    for (int k = 0; k <= degree - r; ++k) c[k] = (1 - t) * c[k] + t * c[k + 1];
  return c[0];
}

void bernstein_roots(const double* coeff, const double* magnitude, int degree, BernsteinRoots& out,
                     const BernsteinPrune* prune) {
  out.count = 0;
  out.truncated = false;
  switch (degree) {
    case 1: roots_of_degree<1>(coeff, magnitude, out, prune); break;
    case 2: roots_of_degree<2>(coeff, magnitude, out, prune); break;
    case 3: roots_of_degree<3>(coeff, magnitude, out, prune); break;
    case 4: roots_of_degree<4>(coeff, magnitude, out, prune); break;
    case 12: roots_of_degree<12>(coeff, magnitude, out, prune); break;
    default: {  // 5..11: elevated to 12 (same polynomial; magnitudes elevated alike)
      double c[kBernsteinMaxDegree + 1], m[kBernsteinMaxDegree + 1];
      for (int k = 0; k <= degree; ++k) c[k] = coeff[k], m[k] = magnitude ? magnitude[k] : std::abs(coeff[k]);
      for (int n = degree; n < kBernsteinMaxDegree; ++n) {
        c[n + 1] = c[n], m[n + 1] = m[n];
        for (int k = n; k >= 1; --k) {
          const double a = static_cast<double>(k) / (n + 1);
          c[k] = a * c[k - 1] + (1 - a) * c[k];
          m[k] = a * m[k - 1] + (1 - a) * m[k];
        }
      }
      roots_of_degree<12>(c, m, out, prune);
      break;
    }
  }
}

bool bernstein_roots_unambiguous(const double* coeff, double error, BernsteinRoots& out, const BernsteinPrune* prune) {
  out.count = 0;
  out.truncated = false;
  Poly<12, 1> p;
  for (int k = 0; k <= 12; ++k) p.v[0][k] = coeff[k];
  return isolate_unambiguous<12>(p, error, 0.0, 1.0, 0, out, prune && prune->skip ? prune : nullptr) && !out.truncated;
}

}  // namespace cdecom
