#pragma once
// The certified motion test of motion-and-planning.md §3 (Schwarzer, Saha & Latombe, T-RO 2005):
// is the straight motion q(τ) = q0 + τ·(q1 − q0), τ ∈ [0, 1], free of the object? Exact clearances
// at the ends of [a, b] and the motion bound M_ab of §2 decide: d(a) + d(b) > M_ab ⇒ free on [a, b];
// else the midpoint m is tested and [a, b] is bisected. The midpoint is first asked only whether its
// clearance exceeds what both halves need (query/clearance_above.h, with a margin); only when it does
// not is its exact clearance computed (query/distance_hint.h, from the last witness triangle). It
// never misses a collision.
#include <cstddef>

#include "cdecom/arm.h"
#include "cdecom/query/arm_mesh.h"

namespace cdecom {

struct MotionCheckOptions {
  QueryOptions query;                // passed to every distance query (traversal, containment)
  std::size_t max_queries = 200000;  // budget of queries (distance or threshold); see MotionCheckResult::exhausted
  // Also decide self-collision (query/self_collision.h). The motion bound M covers every point of
  // the arm, so the gap between two sections changes by at most 2M over an interval: the test runs
  // on c(τ) = min(d_env(τ), d_self(τ)/2), which moves by at most M, with the same rule.
  bool self_collision = false;
};

struct MotionCheckResult {
  bool collision = false;
  // Collision: a τ whose exact clearance is ≤ the contact tolerance ε (exact-algorithm.md §4.3,
  // contact_tolerance()), so the arm touches the object (or, with self_collision, itself) there.
  // Free: −1.
  bool self = false;  // collision: the witness is a self-collision (and not an object contact)
  double witness_tau = -1;
  // Free: a certified lower bound on the clearance along the whole motion, the least
  // (d(a) + d(b) − M_ab)/2 over the accepted intervals (> 0), where a midpoint that passed the
  // threshold test counts with its threshold for d. Collision: 0. With self_collision,
  // d = min(d_env, d_self/2): the object clearance is ≥ it and the self clearance ≥ twice it.
  double clearance_bound = 0;
  // The budget ran out with intervals still undecided (a motion grazing the object with clearance
  // just above ε). Reported as a collision, the conservative answer; witness_tau is then the sampled
  // τ of least clearance, whose clearance may exceed ε.
  bool exhausted = false;
  std::size_t queries = 0;  // distance and threshold queries (one or two per tested τ)
  double seconds = 0;       // wall time of the whole check
  double bound = 0;         // M(q0, q1) of the whole motion
};

// Validates the motion (validate_motion: InputError for bad values, mismatched ends, or |κ|·w ≥ 1
// with flat caps), then decides it. Intervals are processed from τ = 0 forward (depth first), so
// the witness is near the first contact found, not necessarily the first contact.
MotionCheckResult check_motion(const Arm& q0, const Arm& q1, CapModel caps, const ExactObject& object,
                               const MotionCheckOptions& options = {});

}  // namespace cdecom
