// Bernstein root isolation (design note §4.2): simple, double, near-double and end-point roots,
// identically-zero polynomials, and random polynomials against dense sign-change scanning.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "cdecom/math/bernstein_roots.h"

using namespace cdecom;

namespace {

// Bernstein coefficients on [0,1] of scale·Π(λ − r_i) (degree = number of roots).
std::vector<double> from_roots(const std::vector<double>& roots, double scale = 1) {
  std::vector<double> c{scale};  // degree 0
  for (double r : roots) {
    // Multiply by (λ − r), whose Bernstein coefficients are (−r, 1 − r): with degree n → n+1,
    // d_k = (k/(n+1))·c_{k−1}·(1 − r) + ((n+1−k)/(n+1))·c_k·(−r).
    const int n = static_cast<int>(c.size()) - 1;
    std::vector<double> d(n + 2, 0.0);
    for (int k = 0; k <= n + 1; ++k) {
      if (k >= 1) d[k] += double(k) / (n + 1) * c[k - 1] * (1 - r);
      if (k <= n) d[k] += double(n + 1 - k) / (n + 1) * c[k] * (-r);
    }
    c = d;
  }
  return c;
}

std::vector<double> roots_of(const std::vector<double>& c, const std::vector<double>* mag = nullptr) {
  BernsteinRoots out;
  bernstein_roots(c.data(), mag ? mag->data() : nullptr, static_cast<int>(c.size()) - 1, out);
  EXPECT_FALSE(out.truncated);
  for (int k = 1; k < out.count; ++k) EXPECT_LT(out.root[k - 1], out.root[k]);
  for (int k = 0; k < out.count; ++k) {
    EXPECT_GE(out.root[k], 0.0);
    EXPECT_LE(out.root[k], 1.0);
  }
  return {out.root, out.root + out.count};
}

double nearest(const std::vector<double>& xs, double r) {
  double best = std::numeric_limits<double>::infinity();
  for (double x : xs) best = std::min(best, std::abs(x - r));
  return best;
}

}  // namespace

TEST(Bernstein, EvaluationMatchesProductForm) {
  const std::vector<double> c = from_roots({0.2, 0.45, 0.9, 1.7}, 3.0);
  for (double t : {0.0, 0.1, 0.5, 0.77, 1.0})
    EXPECT_NEAR(bernstein_eval(c.data(), 4, t), 3 * (t - .2) * (t - .45) * (t - .9) * (t - 1.7), 1e-15);
}

TEST(Bernstein, SimpleRootsDegree2And4) {
  std::vector<double> r = roots_of(from_roots({0.3, 0.7}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 0.3, 1e-15);
  EXPECT_NEAR(r[1], 0.7, 1e-15);
  r = roots_of(from_roots({0.1, 0.25, 0.6, 0.95}, -2.0));
  ASSERT_EQ(r.size(), 4u);
  EXPECT_NEAR(r[0], 0.1, 1e-15);
  EXPECT_NEAR(r[1], 0.25, 1e-15);
  EXPECT_NEAR(r[2], 0.6, 1e-15);
  EXPECT_NEAR(r[3], 0.95, 1e-15);
  // Roots outside [0,1] are not reported.
  r = roots_of(from_roots({-0.5, 0.4, 1.5, 3.0}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], 0.4, 1e-15);
  EXPECT_TRUE(roots_of(from_roots({-0.5, 1.5})).empty());
  EXPECT_TRUE(roots_of({1.0, 2.0, 0.5}).empty());  // V = 0
}

TEST(Bernstein, DoubleRoots) {
  std::vector<double> r = roots_of(from_roots({0.4, 0.4}));
  ASSERT_FALSE(r.empty());
  EXPECT_LT(nearest(r, 0.4), 1e-7);
  for (double x : r) EXPECT_LT(std::abs(x - 0.4), 1e-7);  // no spurious far candidates
  // Two double roots of a quartic (the tangency pattern of the (E) quartic).
  r = roots_of(from_roots({0.25, 0.25, 0.75, 0.75}));
  EXPECT_LT(nearest(r, 0.25), 1e-7);
  EXPECT_LT(nearest(r, 0.75), 1e-7);
  for (double x : r) EXPECT_LT(std::min(std::abs(x - 0.25), std::abs(x - 0.75)), 1e-7);
  // Exactly representable double root: 0.5.
  r = roots_of(from_roots({0.5, 0.5, 0.125, 0.875}));
  EXPECT_LT(nearest(r, 0.5), 1e-7);
  EXPECT_LT(nearest(r, 0.125), 1e-15);
  EXPECT_LT(nearest(r, 0.875), 1e-15);
}

TEST(Bernstein, NearDoubleRoots) {
  // (λ − 1/2)² − 1e-20: roots 1/2 ± 1e-10; (λ − 1/2)² + 1e-20: none. Either way a candidate near
  // 1/2 is acceptable, and nothing far from it may appear.
  for (double sgn : {-1.0, 1.0}) {
    std::vector<double> c = from_roots({0.5, 0.5});
    for (double& x : c) x += sgn * 1e-20;  // adding a constant adds it to every coefficient
    const std::vector<double> r = roots_of(c);
    if (sgn < 0) {
      ASSERT_FALSE(r.empty());
      EXPECT_LT(nearest(r, 0.5), 1e-7);
    }
    for (double x : r) EXPECT_LT(std::abs(x - 0.5), 1e-7);
  }
  // Well-separated near-double pair 1e-4 apart is resolved into two roots.
  const std::vector<double> r = roots_of(from_roots({0.3, 0.3001, 0.6, 2.0}));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], 0.3, 1e-13);
  EXPECT_NEAR(r[1], 0.3001, 1e-13);
  EXPECT_NEAR(r[2], 0.6, 1e-15);
}

TEST(Bernstein, IdenticallyZero) {
  for (int deg : {2, 4}) {
    std::vector<double> c(deg + 1, 0.0);
    std::vector<double> r = roots_of(c);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[0], 0.0);
    EXPECT_EQ(r[1], 0.5);
    EXPECT_EQ(r[2], 1.0);
    // Cancelled to rounding level: ambiguous relative to the given magnitudes.
    std::vector<double> m(deg + 1, 1.0);
    for (int k = 0; k <= deg; ++k) c[k] = (k % 2 ? 1 : -1) * 1e-16;
    r = roots_of(c, &m);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[1], 0.5);
    // Tiny coefficients with tiny magnitudes are genuine: their roots are found.
    c = from_roots(deg == 2 ? std::vector<double>{0.2, 0.7} : std::vector<double>{0.2, 0.4, 0.6, 0.8},
                   1e-30);
    std::vector<double> mt(deg + 1);
    for (int k = 0; k <= deg; ++k) mt[k] = std::abs(c[k]);
    r = roots_of(c, &mt);
    EXPECT_EQ(static_cast<int>(r.size()), deg);
    EXPECT_NEAR(r[0], 0.2, 1e-15);
  }
}

TEST(Bernstein, RootsAtTheEndpoints) {
  std::vector<double> r = roots_of(from_roots({0.0, 1.0}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_LE(r[0], 0x1p-50);
  EXPECT_GE(r[1], 1 - 0x1p-50);
  r = roots_of(from_roots({0.0, 0.5, 1.0, 0.8}));
  ASSERT_EQ(r.size(), 4u);
  EXPECT_LE(r[0], 0x1p-50);
  EXPECT_NEAR(r[1], 0.5, 1e-15);
  EXPECT_NEAR(r[2], 0.8, 1e-15);
  EXPECT_GE(r[3], 1 - 0x1p-50);
  // Double root at 0 (λ²): still a candidate at 0.
  r = roots_of(from_roots({0.0, 0.0, 0.7, 3.0}));
  EXPECT_LE(nearest(r, 0.0), 0x1p-50);
  EXPECT_LT(nearest(r, 0.7), 1e-15);
}

TEST(Bernstein, RandomAgainstDenseSignScan) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n_scan = 4000;
  int total_changes = 0;
  for (int it = 0; it < 10000; ++it) {
    const int deg = (it % 2) ? 4 : 2;
    std::vector<double> c(deg + 1);
    for (double& x : c) x = u(rng);
    const std::vector<double> r = roots_of(c);
    double cmax = 0;
    for (double x : c) cmax = std::max(cmax, std::abs(x));
    // Every sign change of a dense scan is bracketed by an emitted root.
    double prev = bernstein_eval(c.data(), deg, 0.0);
    for (int k = 1; k <= n_scan; ++k) {
      const double t0 = double(k - 1) / n_scan, t1 = double(k) / n_scan;
      const double cur = bernstein_eval(c.data(), deg, t1);
      if ((prev < 0 && cur > 0) || (prev > 0 && cur < 0)) {
        ++total_changes;
        bool found = false;
        for (double x : r) found |= (x >= t0 - 0x1p-50 && x <= t1 + 0x1p-50);
        EXPECT_TRUE(found) << "sign change in [" << t0 << ", " << t1 << "] missed, case " << it;
      }
      prev = cur;
    }
    // Every emitted root is a root (random coefficients have no clusters at this level).
    for (double x : r) EXPECT_LE(std::abs(bernstein_eval(c.data(), deg, x)), 1e-12 * cmax) << it;
    if (HasFailure()) break;
  }
  EXPECT_GT(total_changes, 5000);
}

TEST(Bernstein, RandomKnownRoots) {
  // Quartics with four known roots in [0,1] at least 1e-3 apart: all found to 1e-12.
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0, 1), s(-5, 5);
  double max_err = 0;
  for (int it = 0; it < 10000; ++it) {
    std::vector<double> roots(4);
    for (double& x : roots) x = u(rng);
    std::sort(roots.begin(), roots.end());
    bool separated = true;
    for (int k = 1; k < 4; ++k) separated &= roots[k] - roots[k - 1] > 1e-3;
    if (!separated) continue;
    const std::vector<double> r = roots_of(from_roots(roots, s(rng)));
    ASSERT_EQ(r.size(), 4u) << it;
    for (int k = 0; k < 4; ++k) max_err = std::max(max_err, std::abs(r[k] - roots[k]));
  }
  EXPECT_LT(max_err, 1e-11);
}

// Degrees 5..12 (the sub-arc–sub-arc kernel uses 12; 5..11 are elevated to 12): known simple
// roots, some outside [0, 1], and evaluation against the product form.
// The refinement's contract (bernstein_roots.h): each simple root comes back within 2^-50 of a sign
// change, up to the rounding of the coefficients it was refined on (subdivision errs by a few u·Σ|c|,
// which moves a root by that over |p'|). Checked in long double (64-bit mantissa) on the double
// coefficients themselves, so nominal-root rounding plays no part. Degrees 2, 3, 4 and 12.
TEST(Bernstein, RefinedRootsBracketASignChangeWithin2ToMinus50) {
  const auto eval = [](std::vector<long double> d, long double t) {
    for (std::size_t r = 1; r < d.size(); ++r)
      for (std::size_t k = 0; k + r < d.size(); ++k) d[k] = (1 - t) * d[k] + t * d[k + 1];
    return d[0];
  };
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0, 1), s(-5, 5);
  int checked = 0;
  for (int it = 0; it < 20000; ++it) {
    const int deg = std::array<int, 4>{2, 3, 4, 12}[it % 4];
    std::vector<double> roots(deg);
    for (double& x : roots) x = u(rng);
    std::sort(roots.begin(), roots.end());
    bool separated = true;
    for (int k = 1; k < deg; ++k) separated &= roots[k] - roots[k - 1] > 0.02;
    if (!separated || roots[0] < 1e-3 || roots[deg - 1] > 1 - 1e-3) continue;
    const std::vector<double> c = from_roots(roots, s(rng));
    const std::vector<long double> cl(c.begin(), c.end());
    std::vector<long double> dc(deg);  // p' = D·Σ(c_{k+1} − c_k)·B_{k,D−1}
    long double sum_abs = 0;
    for (int k = 0; k < deg; ++k) dc[k] = deg * (cl[k + 1] - cl[k]);
    for (long double x : cl) sum_abs += std::abs(x);
    const std::vector<double> r = roots_of(c);
    ASSERT_EQ(static_cast<int>(r.size()), deg) << it;
    for (double x : r) {
      const long double delta = 0x1p-50L + 64 * 0x1p-53L * sum_abs / std::abs(eval(dc, x));
      const long double below = eval(cl, x - delta), above = eval(cl, x + delta);
      EXPECT_TRUE((below < 0 && above > 0) || (below > 0 && above < 0))
          << "degree " << deg << ", root " << x << ", delta " << static_cast<double>(delta) << ", case " << it;
      ++checked;
    }
    if (HasFailure()) break;
  }
  EXPECT_GT(checked, 5000);
}

TEST(Bernstein, HigherDegreesKnownRoots) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0.02, 0.98), outside(1.1, 2.0);
  for (int degree = 5; degree <= 12; ++degree)
    for (int it = 0; it < 200; ++it) {
      std::vector<double> inside, all;
      for (int k = 0; k < degree; ++k) {
        const double r = k % 3 == 2 ? -outside(rng) : u(rng);
        all.push_back(r);
        if (r >= 0) inside.push_back(r);
      }
      std::sort(inside.begin(), inside.end());
      bool separated = true;
      for (std::size_t k = 1; k < inside.size(); ++k) separated &= inside[k] - inside[k - 1] > 1e-2;
      if (!separated) continue;
      const std::vector<double> c = from_roots(all);
      const std::vector<double> r = roots_of(c);
      ASSERT_EQ(r.size(), inside.size()) << "degree " << degree << " it " << it;
      for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], inside[k], 1e-9) << degree;
      double prod = 1;
      for (double x : all) prod *= 0.37 - x;
      EXPECT_NEAR(bernstein_eval(c.data(), degree, 0.37), prod, 1e-13) << degree;
    }
}

TEST(Bernstein, PruneDropsOnlyTheSkippedIntervals) {
  // Skipping everything that does not reach past 0.5 keeps the roots above it, at full precision,
  // and is asked about intervals in left-to-right order (the arc–arc kernel evaluates roots as it goes).
  const std::vector<double> c = from_roots({0.1, 0.2, 0.35, 0.6, 0.8, 0.9, 0.95, 0.15, 0.55, 0.7, 0.3, 0.05});
  struct Log {
    double last_a = -1;
    bool ordered = true;
    int calls = 0;
  } log;
  BernsteinPrune prune;
  prune.ctx = &log;
  prune.skip = [](void* p, double a, double b) {
    Log& l = *static_cast<Log*>(p);
    l.ordered &= a >= l.last_a;
    l.last_a = a, ++l.calls;
    return b <= 0.5;
  };
  BernsteinRoots out;
  bernstein_roots(c.data(), nullptr, 12, out, &prune);
  const std::vector<double> all = roots_of(c), kept(out.root, out.root + out.count);
  EXPECT_EQ(all.size(), 12u);
  std::vector<double> above;
  for (double r : all)
    if (r > 0.5) above.push_back(r);
  ASSERT_EQ(kept.size(), above.size());
  for (std::size_t k = 0; k < kept.size(); ++k) EXPECT_EQ(kept[k], above[k]);
  EXPECT_TRUE(log.ordered);
  EXPECT_GT(log.calls, 1);
  // A prune that never skips changes nothing.
  prune.skip = [](void*, double, double) { return false; };
  bernstein_roots(c.data(), nullptr, 12, out, &prune);
  ASSERT_EQ(static_cast<std::size_t>(out.count), all.size());
  for (int k = 0; k < out.count; ++k) EXPECT_EQ(out.root[k], all[static_cast<std::size_t>(k)]);
}

// One error bound for all coefficients (the arc–arc kernel's first pass): where no sign is
// ambiguous it gives exactly bernstein_roots' roots with magnitudes at that bound, pruned or not;
// where one is (a double root, a coefficient at noise level) it declines, so the caller can redo
// it with per-coefficient magnitudes.
TEST(Bernstein, UniformBoundMatchesOrDeclines) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.01, 0.99), scale(-3, 3);
  const double kU = 0x1p-53;
  int matched = 0;
  for (int it = 0; it < 2000; ++it) {
    std::vector<double> roots(12);
    for (double& x : roots) x = it % 2 ? u(rng) : 1 + u(rng);  // half of them: no root in [0, 1]
    const std::vector<double> c = from_roots(roots, scale(rng));
    double cmax = 0;
    for (double x : c) cmax = std::max(cmax, std::abs(x));
    const double error = 64 * kU * cmax;
    const std::vector<double> mag(13, error / (32 * kU));
    BernsteinRoots fast;
    if (!bernstein_roots_unambiguous(c.data(), error, fast)) continue;  // clustered roots: declined
    ++matched;
    const std::vector<double> ref = roots_of(c, &mag);
    ASSERT_EQ(static_cast<std::size_t>(fast.count), ref.size()) << it;
    for (int k = 0; k < fast.count; ++k) EXPECT_EQ(fast.root[k], ref[static_cast<std::size_t>(k)]) << it;
  }
  EXPECT_GT(matched, 1000);
  // A double root at 0.4: its coefficients' signs there are ambiguous at any bound above the noise.
  const std::vector<double> twice = from_roots({0.4, 0.4, 0.1, 0.8, 1.5, 1.7, 2, 3, -1, -2, 4, 5});
  BernsteinRoots out;
  EXPECT_FALSE(bernstein_roots_unambiguous(twice.data(), 64 * kU, out));
  // The identically-zero polynomial is ambiguous everywhere; a prune that skips everything leaves
  // nothing to decide.
  const std::vector<double> zero(13, 0.0);
  EXPECT_FALSE(bernstein_roots_unambiguous(zero.data(), 0, out));
  BernsteinPrune all;
  all.skip = [](void*, double, double) { return true; };
  EXPECT_TRUE(bernstein_roots_unambiguous(zero.data(), 0, out, &all));
  EXPECT_EQ(out.count, 0);
}
