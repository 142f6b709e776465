// Bernstein root isolation on [0, 1] (design note §4.2): Descartes' rule for Bernstein form,
// de Casteljau subdivision to depth 50, safeguarded Newton refinement to |Δλ| ≤ 2^-50.
#include "cdecom/math/bernstein_roots.h"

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

// Coefficients of one sub-interval, with their error magnitudes carried through subdivision.
template <int D>
struct Poly {
  double c[D + 1];
  double m[D + 1];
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

// Value and derivative at t by de Casteljau: the last two values of the scheme are the two
// degree-(D−1) halves, whose difference times D is p'(t).
template <int D>
inline double eval_with_derivative(const double* coeff, double t, double& derivative) {
  double c[D + 1];
  for (int k = 0; k <= D; ++k) c[k] = coeff[k];
  const double s = 1 - t;
  for (int r = 1; r < D; ++r)
    for (int k = 0; k <= D - r; ++k) c[k] = s * c[k] + t * c[k + 1];
  derivative = D * (c[1] - c[0]);
  return s * c[0] + t * c[1];
}

template <int D>
inline double eval(const double* coeff, double t) {
  double unused;
  return eval_with_derivative<D>(coeff, t, unused);
}

// Split p on [0,1] at 1/2 into left and right halves (de Casteljau).
template <int D>
void split(const Poly<D>& p, Poly<D>& left, Poly<D>& right) {
  // Each averaging pass errs by ≤ u·|value|; errors already present are only averaged.
  double c[D + 1], m[D + 1], cmax = 0;
  for (int k = 0; k <= D; ++k) c[k] = p.c[k], m[k] = p.m[k], cmax = std::max(cmax, std::abs(c[k]));
  left.extra = right.extra = p.extra + D * kUnitRoundoff * cmax;
  left.c[0] = c[0], left.m[0] = m[0];
  right.c[D] = c[D], right.m[D] = m[D];
  for (int r = 1; r <= D; ++r) {
    for (int k = 0; k <= D - r; ++k) {
      c[k] = 0.5 * (c[k] + c[k + 1]);
      m[k] = 0.5 * (m[k] + m[k + 1]);
    }
    left.c[r] = c[0], left.m[r] = m[0];
    right.c[D - r] = c[D - r], right.m[D - r] = m[D - r];
  }
}

// Exactly one simple root between f(0) = c_0 and f(1) = c_D of opposite signs: Newton's method
// kept inside the bracket (design note §4.2 names bisection or Illinois; Newton with the derivative
// de Casteljau gives for free converges quadratically, and the bracket still ends ≤ 2^-50 wide).
// A step that would leave the bracket, or would not halve the step before it, bisects instead.
template <int D>
double refine(const Poly<D>& p, double a, double b) {
  double lo = 0, hi = 1, flo = p.c[0];
  const double tol = kRootTol / (b - a);  // in the local parameter
  double x = p.c[0] / (p.c[0] - p.c[D]);  // regula falsi from the ends
  if (!(x > lo && x < hi)) x = 0.5;
  double last_step = 1;
  for (int it = 0; it < 200; ++it) {
    double df;
    const double fx = eval_with_derivative<D>(p.c, x, df);
    if (fx == 0) return a + x * (b - a);
    if ((fx < 0) == (flo < 0))
      lo = x, flo = fx;
    else
      hi = x;
    if (!(hi - lo > tol)) break;
    double step = fx / df;
    // Newton converges from one side and leaves the bracket's far end behind: once the step is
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
void isolate(const Poly<D>& p, double a, double b, int depth, BernsteinRoots& out, const BernsteinPrune* prune) {
  if (prune && prune->skip(prune->ctx, a, b)) return;
  bool amb[D + 1];
  int n_amb = 0;
  for (int k = 0; k <= D; ++k) {
    amb[k] = std::abs(p.c[k]) <= kAmbiguity * p.m[k] + p.extra;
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
    const int s = p.c[k] > 0 ? 1 : -1;
    if (last != 0 && s != last) ++variations;
    last = s;
  }
  if (!interior_amb && variations == 0) {
    if (amb[D]) emit(out, b);
    return;
  }
  if (n_amb == 0 && variations == 1) {  // exactly one root, bracketed by c_0 and c_D
    emit(out, refine<D>(p, a, b));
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
    Poly<D> left, right;
    split<D>(p, left, right);
    isolate<D>(left, a, mid, depth + 1, out, prune);
    isolate<D>(right, mid, b, depth + 1, out, prune);
  }
  if (amb[D] || stop_ambiguous) emit(out, b);
}

template <int D>
void roots_of_degree(const double* coeff, const double* magnitude, BernsteinRoots& out, const BernsteinPrune* prune) {
  Poly<D> p;
  for (int k = 0; k <= D; ++k) {
    p.c[k] = coeff[k];
    p.m[k] = magnitude ? magnitude[k] : std::abs(coeff[k]);
  }
  isolate<D>(p, 0.0, 1.0, 0, out, prune && prune->skip ? prune : nullptr);
}

}  // namespace

double bernstein_eval(const double* coeff, int degree, double t) {
  switch (degree) {
    case 0: return coeff[0];
    case 1: return eval<1>(coeff, t);
    case 2: return eval<2>(coeff, t);
    case 3: return eval<3>(coeff, t);
    case 4: return eval<4>(coeff, t);
    case 12: return eval<12>(coeff, t);
    default: {  // 5..11: de Casteljau on a copy
      double c[kBernsteinMaxDegree + 1];
      for (int k = 0; k <= degree; ++k) c[k] = coeff[k];
      for (int r = 1; r <= degree; ++r)
        for (int k = 0; k <= degree - r; ++k) c[k] = (1 - t) * c[k] + t * c[k + 1];
      return c[0];
    }
  }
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

}  // namespace cdecom
