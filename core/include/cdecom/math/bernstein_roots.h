#pragma once
// Real roots on [0, 1] of a polynomial in Bernstein form (degree 1..12; the sub-arc–triangle
// kernel uses 2 and 4, the sub-arc–sub-arc kernel 12; degrees 5..11 are elevated to 12),
// by Descartes' rule of signs with de Casteljau subdivision and Halley refinement (design note
// §4.2). Coefficients whose magnitude is below 32u·(sum of |terms| of their formula) are treated
// as sign-ambiguous; they force subdivision, and an interval whose coefficients are all ambiguous
// emits {a, (a+b)/2, b} (this covers identically-zero polynomials); so does an interval of width
// 2^-40 that is still ambiguous. Near-double roots and
// unresolved clusters are emitted as candidates, so the output is a superset of the roots up to
// |Δλ| ≤ 2^-50. No heap allocation.
namespace cdecom {

constexpr int kBernsteinMaxDegree = 12;
constexpr int kBernsteinMaxRoots = 64;

struct BernsteinRoots {
  int count = 0;
  bool truncated = false;  // more candidates than kBernsteinMaxRoots (never seen in practice)
  double root[kBernsteinMaxRoots];  // increasing, in [0, 1]
};

// Optional pruning: skip(ctx, a, b) true means no root in [a, b] matters to the caller (a
// branch-and-bound lower bound there already exceeds its best), so the subdivision drops it.
struct BernsteinPrune {
  bool (*skip)(void* ctx, double a, double b) = nullptr;  // may update the caller's state
  void* ctx = nullptr;
};

// coeff[0..degree]: Bernstein coefficients on [0, 1]. magnitude[0..degree] (≥ 0): the sum of the
// absolute values of the terms each coefficient was computed from (its rounding-error scale);
// pass nullptr to use |coeff| itself. Precondition: 1 ≤ degree ≤ kBernsteinMaxDegree. With prune,
// the output is the same superset restricted to the intervals not skipped.
void bernstein_roots(const double* coeff, const double* magnitude, int degree, BernsteinRoots& out,
                     const BernsteinPrune* prune = nullptr);

// The same for degree 12 with one absolute error bound for every coefficient (`error`, its
// ambiguity threshold, in place of 32u·magnitude), while no sign is ambiguous: cheaper, since the
// subdivision carries no magnitudes. When it returns true, `out` is what bernstein_roots gives for
// any magnitudes with 32u·magnitude[k] ≤ error; false (out unspecified) at the first ambiguous
// interval not pruned, or on truncation: the caller then calls bernstein_roots with its magnitudes.
bool bernstein_roots_unambiguous(const double* coeff, double error, BernsteinRoots& out,
                                 const BernsteinPrune* prune = nullptr);

// Value at t of the Bernstein polynomial coeff[0..degree] (de Casteljau).
double bernstein_eval(const double* coeff, int degree, double t);

}  // namespace cdecom
