#include "cdecom/motion/certified_motion.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <vector>

#include "cdecom/motion/motion_bound.h"
#include "cdecom/query/clearance_above.h"
#include "cdecom/query/distance_hint.h"
#include "cdecom/query/self_collision.h"

namespace cdecom {

namespace {

struct Interval {
  double a, da, b, db, M;  // clearance lower bounds at a and b, and M_ab
};

// Relative slack on M_ab so that rounding in q(a), q(b) and M itself never tips a contact to free.
constexpr double kBoundSlack = 1e-9;

// A midpoint is first asked only "is c(m) > t?", t just above what both halves need (§3 with the
// halves' own bounds): most midpoints of a free motion pass, at a fraction of a distance's cost
// (query/clearance_above.h). The margin keeps the reported clearance bound informative: an accepted
// half then has (d_a + t − M)/2 ≥ kMargin·min(d_a, d_b)/2.
constexpr double kMargin = 0.25;

}  // namespace

MotionCheckResult check_motion(const Arm& q0, const Arm& q1, CapModel caps, const ExactObject& object,
                               const MotionCheckOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  validate_motion(q0, q1, caps);
  MotionCheckResult result;
  result.bound = motion_bound(q0, q1);

  // One PreparedArm and three scratch arms reused across the whole bisection.
  PreparedArm prepared;
  Arm q, qa, qb;
  double least = std::numeric_limits<double>::infinity(), least_tau = 0;
  int hint = -1;  // the last environment witness: the next search starts there (query/distance_hint.h)
  // The self query of the arm prepared last, when the threshold test already made it (else unset):
  // a midpoint that fails the test needs it again for its exact clearance.
  std::optional<SelfDistance> self_here;
  struct Clearance {
    bool collision;
    double distance;
    bool self;
  };
  auto prepare = [&](double tau) {
    interpolate(q0, q1, tau, q);
    prepare_arm(q, caps, prepared);
    self_here.reset();
  };
  auto self_query = [&]() -> const SelfDistance& {
    if (!self_here) self_here = self_distance(prepared);
    return *self_here;
  };
  // c(τ) exactly, for the arm prepared at τ.
  auto clearance = [&](double tau) {
    ++result.queries;
    const ArmMeshDistance d = distance_from_hint(prepared, object, hint, options.query);
    if (d.triangle >= 0) hint = d.triangle;
    Clearance c{d.collision, d.distance, false};
    if (options.self_collision && !c.collision) {
      // Half the self gap: it may shrink at twice the rate M bounds (header comment).
      const SelfDistance& s = self_query();
      if (s.collision || 0.5 * s.distance < c.distance) c = {s.collision, 0.5 * s.distance, true};
    }
    if (c.distance < least) least = c.distance, least_tau = tau;
    return c;
  };
  // c(τ) > t, for the arm prepared at τ: the self half (when asked), then the environment, early exit.
  auto above = [&](double t) {
    ++result.queries;
    if (options.self_collision && !(0.5 * self_query().distance > t)) return false;
    return clearance_above(prepared, object, t, options.query);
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
  auto bound = [&](double a, double b) {
    interpolate(q0, q1, a, qa);
    interpolate(q0, q1, b, qb);
    return motion_bound(qa, qb) * (1.0 + kBoundSlack);
  };
  auto accept = [&](double da, double db, double M) {
    result.clearance_bound = std::min(result.clearance_bound, 0.5 * (da + db - M));
  };

  prepare(0.0);
  const Clearance d0 = last = clearance(0.0);
  if (d0.collision) return finish(true, 0.0);
  prepare(1.0);
  const Clearance d1 = last = clearance(1.0);
  if (d1.collision) return finish(true, 1.0);

  result.clearance_bound = std::numeric_limits<double>::infinity();
  std::vector<Interval> stack{{0.0, d0.distance, 1.0, d1.distance, bound(0.0, 1.0)}};
  while (!stack.empty()) {
    const Interval I = stack.back();
    stack.pop_back();
    // §3: a contact at τ* would need d(a) ≤ M(τ* − a)/(b − a) and d(b) ≤ M(b − τ*)/(b − a).
    if (I.da + I.db > I.M) {
      accept(I.da, I.db, I.M);
      continue;
    }
    const double m = 0.5 * (I.a + I.b);
    if (result.queries >= options.max_queries || !(m > I.a && m < I.b)) {
      result.exhausted = true;
      return finish(true, least_tau);
    }
    const double Ml = bound(I.a, m), Mr = bound(m, I.b);
    prepare(m);
    // Both halves pass if c(m) > max(M_am − d_a, M_mb − d_b); asked with a margin above that.
    const double t = std::max(Ml - I.da, Mr - I.db) + kMargin * std::min(I.da, I.db);
    if (above(t)) {
      accept(I.da, t, Ml);
      accept(t, I.db, Mr);
      continue;
    }
    const Clearance dm = last = clearance(m);
    if (dm.collision) return finish(true, m);
    stack.push_back({m, dm.distance, I.b, I.db, Mr});  // right half after the left one
    stack.push_back({I.a, I.da, m, dm.distance, Ml});
  }
  return finish(false, -1);
}

}  // namespace cdecom
