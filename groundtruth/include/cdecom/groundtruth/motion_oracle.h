#pragma once
// Ground truth for motions (motion-and-planning.md §2–3, issue 10 item 4): the certified oracle
// (oracle.h) sampled along q(τ) = q0 + τ·(q1 − q0) at steps h, with the motion bound of §2 between
// samples. Its brackets come from CGAL, not from the exact method, so the exact certified test can
// be checked against it. The separation sep(τ) is M-Lipschitz in τ (§2), hence on [a, b]
//   lo(a) + lo(b) > M_ab             ⇒ no contact on [a, b]  (certified free there),
//   verdict collide at a sample τ_k  ⇒ the motion collides (certified, witness τ_k);
// other intervals are halved down to h_min; what is left undecided makes the motion UNRESOLVED.
#include <cstddef>

#include "cdecom/arm.h"
#include "cdecom/groundtruth/oracle.h"

namespace cdecom {

struct MotionOracleOptions {
  double h = 1.0 / 64;          // first sampling step in τ
  double h_min = 1.0 / 65536;   // smallest step; below it an undecided interval stays unresolved
  std::size_t max_samples = 4096;  // oracle evaluations per motion
  // Per sample: the bound test needs lo within a small factor of the separation, not to 1e-6, so the
  // brackets are refined to 1 % (plus the oracle's absolute 1e-9·L) and each sample is capped.
  OracleOptions config = [] {
    OracleOptions o;
    o.tolerance_rel = 1e-2;
    o.max_samples = 20000;
    return o;
  }();
};

struct MotionOracleResult {
  Verdict verdict = Verdict::unresolved;
  double witness_tau = -1;         // collide: a sample the oracle certified colliding
  double clearance_lo = 0;         // free: certified lower bound on the separation along the motion
  double least_hi = 0;             // least certified upper bound on the separation at a sample
  double least_hi_tau = 0;         // where it was attained (a grazing motion's closest sample)
  std::size_t samples = 0;         // oracle evaluations
};

// Validates the motion (validate_motion: InputError). Deterministic.
MotionOracleResult evaluate_motion(const Oracle& oracle, const Arm& q0, const Arm& q1, CapModel caps,
                                   const MotionOracleOptions& options = {});

}  // namespace cdecom
