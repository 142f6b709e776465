#include "cdecom/groundtruth/motion_oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cdecom/motion/motion_bound.h"

namespace cdecom {

namespace {
struct Sample {
  double tau, lo;
};
}  // namespace

MotionOracleResult evaluate_motion(const Oracle& oracle, const Arm& q0, const Arm& q1, CapModel caps,
                                   const MotionOracleOptions& options) {
  validate_motion(q0, q1, caps);
  MotionOracleResult res;
  res.least_hi = std::numeric_limits<double>::infinity();
  res.clearance_lo = std::numeric_limits<double>::infinity();
  Arm q, qa, qb;
  bool collided = false, undecided = false;
  auto sample = [&](double tau) {
    interpolate(q0, q1, tau, q);
    ++res.samples;
    const OracleResult r = oracle.evaluate(q, caps, options.config);
    if (r.hi < res.least_hi) res.least_hi = r.hi, res.least_hi_tau = tau;
    if (r.verdict == Verdict::collide && !collided) collided = true, res.witness_tau = tau;
    return Sample{tau, r.lo};
  };
  // Level 1: the evenly spaced samples, endpoints included.
  const std::size_t n = static_cast<std::size_t>(std::ceil(1.0 / options.h - 1e-9));
  std::vector<Sample> s;
  for (std::size_t k = 0; k <= n && !collided; ++k) s.push_back(sample(k == n ? 1.0 : double(k) / double(n)));
  if (collided) {
    res.verdict = Verdict::collide;
    return res;
  }
  // Between samples: the motion bound decides, or the interval is halved.
  std::vector<std::pair<Sample, Sample>> todo;
  for (std::size_t k = n; k-- > 0;) todo.push_back({s[k], s[k + 1]});
  while (!todo.empty() && !collided) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    interpolate(q0, q1, a.tau, qa);
    interpolate(q0, q1, b.tau, qb);
    const double M = motion_bound(qa, qb) * (1 + 1e-9);
    if (a.lo + b.lo > M) {
      res.clearance_lo = std::min(res.clearance_lo, 0.5 * (a.lo + b.lo - M));
      continue;
    }
    if (b.tau - a.tau <= options.h_min || res.samples >= options.max_samples) {
      undecided = true;
      continue;
    }
    const Sample m = sample(0.5 * (a.tau + b.tau));
    todo.push_back({m, b});
    todo.push_back({a, m});
  }
  res.verdict = collided ? Verdict::collide : undecided ? Verdict::unresolved : Verdict::free;
  if (res.verdict != Verdict::free) res.clearance_lo = 0;
  return res;
}

}  // namespace cdecom
