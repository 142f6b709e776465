#pragma once
// Shared helpers for the distance-kernel tests: random sub-arcs and triangles, and a dense
// backbone-sampling oracle with local refinement (design note §5, round model).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/distance/point_triangle.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/kinematics/subarc.h"
#include "test_geometry.h"

namespace cdecom::test {

inline double random_kappa(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, 7);
  std::uniform_real_distribution<double> u(-4, 4);
  switch (pick(rng)) {
    case 0: return 0.0;
    case 1: return 1e-12;
    case 2: return -1e-12;
    case 3: return 1e-7;
    case 4: return -1e-7;
    default: return u(rng);
  }
}

// One random sub-arc (bend ≤ 90°) of a one-section arm with a random base pose.
inline SubArc random_subarc(std::mt19937_64& rng, double w = 0.1) {
  std::uniform_real_distribution<double> len(0.2, 1.5), phi(-kPi, kPi);
  Arm arm;
  arm.base = random_frame(rng, 1.0);
  arm.sections.push_back({random_kappa(rng), len(rng), phi(rng), w});
  std::vector<SubArc> subs = make_subarcs(arm, forward_kinematics(arm));
  std::uniform_int_distribution<std::size_t> j(0, subs.size() - 1);
  return subs[j(rng)];
}

inline Vec3 arc_point(const SubArc& arc, double sigma) { return backbone_point(arc.f0, arc.kappa, sigma); }
inline Vec3 arc_tangent(const SubArc& arc, double sigma) {
  return backbone_tangent(arc.f0, arc.kappa, sigma);
}

// Minimum of f over [0, ℓ] by dense sampling (n+1 samples, spacing h = ℓ/n), then golden-section
// refinement around every sampled local minimum within h of the best one.
struct OracleResult {
  double d_h;      // dense-sampling value (an upper bound, ≤ d_true + h/2)
  double h;        // sample spacing
  double refined;  // refined value (an upper bound, ≈ d_true)
};

inline OracleResult sample_and_refine(const std::function<double(double)>& f, double len, int n) {
  std::vector<double> v(n + 1);
  const double h = len / n;
  for (int k = 0; k <= n; ++k) v[k] = f(k == n ? len : k * h);
  const double d_h = *std::min_element(v.begin(), v.end());
  double refined = d_h;
  const double phi = 0.5 * (std::sqrt(5.0) - 1);
  for (int k = 0; k <= n; ++k) {
    if (v[k] > d_h + h) continue;
    if (k > 0 && v[k - 1] < v[k]) continue;
    if (k < n && v[k + 1] < v[k]) continue;
    double lo = std::max(0.0, (k - 1) * h), hi = std::min(len, (k + 1) * h);
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 80; ++it) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = f(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = f(x2);
      }
    }
    refined = std::min({refined, f1, f2, f(lo), f(hi)});
  }
  return {d_h, h, refined};
}

}  // namespace cdecom::test
