#include "cdecom/motion/certified_motion.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

#include "cdecom/motion/motion_bound.h"
#include "cdecom/query/self_collision.h"

namespace cdecom {

namespace {

struct Interval {
  double a, da, b, db;
};

// Relative slack on M_ab so that rounding in q(a), q(b) and M itself never tips a contact to free.
constexpr double kBoundSlack = 1e-9;

}  // namespace

MotionCheckResult check_motion(const Arm& q0, const Arm& q1, CapModel caps, const ExactObject& object,
                               const MotionCheckOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  validate_motion(q0, q1, caps);
  MotionCheckResult result;
  result.bound = motion_bound(q0, q1);

  // One PreparedArm and two scratch arms reused across the whole bisection.
  PreparedArm prepared;
  Arm q, qa, qb;
  double least = std::numeric_limits<double>::infinity(), least_tau = 0;
  struct Clearance {
    bool collision;
    double distance;
    bool self;
  };
  auto clearance = [&](double tau) {
    interpolate(q0, q1, tau, q);
    prepare_arm(q, caps, prepared);
    ++result.queries;
    const ArmMeshDistance d = distance(prepared, object, options.query);
    Clearance c{d.collision, d.distance, false};
    if (options.self_collision && !c.collision) {
      // Half the self gap: it may shrink at twice the rate M bounds (header comment).
      const SelfDistance s = self_distance(prepared);
      if (s.collision || 0.5 * s.distance < c.distance) c = {s.collision, 0.5 * s.distance, true};
    }
    if (c.distance < least) least = c.distance, least_tau = tau;
    return c;
  };
  Clearance last{false, 0, false};
  auto finish = [&](bool collision, double tau) {
    result.collision = collision;
    result.self = collision && last.collision && last.self;
    result.witness_tau = collision ? tau : -1;
    if (collision) result.clearance_bound = 0;
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  };

  const Clearance d0 = last = clearance(0.0);
  if (d0.collision) return finish(true, 0.0);
  const Clearance d1 = last = clearance(1.0);
  if (d1.collision) return finish(true, 1.0);

  result.clearance_bound = std::numeric_limits<double>::infinity();
  std::vector<Interval> stack{{0.0, d0.distance, 1.0, d1.distance}};
  while (!stack.empty()) {
    const Interval I = stack.back();
    stack.pop_back();
    interpolate(q0, q1, I.a, qa);
    interpolate(q0, q1, I.b, qb);
    const double M = motion_bound(qa, qb) * (1.0 + kBoundSlack);
    // §3: a contact at τ* would need d(a) ≤ M(τ* − a)/(b − a) and d(b) ≤ M(b − τ*)/(b − a).
    if (I.da + I.db > M) {
      result.clearance_bound = std::min(result.clearance_bound, 0.5 * (I.da + I.db - M));
      continue;
    }
    const double m = 0.5 * (I.a + I.b);
    if (result.queries >= options.max_queries || !(m > I.a && m < I.b)) {
      result.exhausted = true;
      return finish(true, least_tau);
    }
    const Clearance dm = last = clearance(m);
    if (dm.collision) return finish(true, m);
    stack.push_back({m, dm.distance, I.b, I.db});  // right half after the left one
    stack.push_back({I.a, I.da, m, dm.distance});
  }
  return finish(false, -1);
}

}  // namespace cdecom
