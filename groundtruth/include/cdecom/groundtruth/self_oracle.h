#pragma once
// The dense self-collision oracle (motion-and-planning.md §4, the rule of core's
// query/self_collision.h restated here): certified brackets by best-first bisection over pairs of
// backbone pieces, independent of the sub-arc–sub-arc kernel (only the kinematics and, for flat
// caps, the point–solid distance of exact-algorithm.md §2 are shared). Validation only.
//
// Certificate (round caps). For pieces [a, b] of section i and [c, d] of section j (bends ≤ π/2),
// every backbone point lies within its piece's sagitta of the chord, so
//   dist(Γ_i[a,b], Γ_j[c,d]) ≥ dist(chord, chord) − sag_ab − sag_cd   (segment–segment, own code),
// and every sampled |P_i(σ) − P_j(τ)| is attained. The clearance is c = min over counted pairs of
// (|P_i − P_j| − w_i − w_j); lo is the least live lower bound minus η, hi the least sample plus η,
// η = 1e-13·L.
// Flat caps: the same lower bound on the round-capped counted pieces (which contain the flat ones)
// is a certified lower bound; upper bounds are attained flat points: disc points of both sections
// (x = P_i + w_i·v, v the unit direction toward P_j within the normal disc) and, where the other
// section counts whole, the exact signed point–solid distance of x (≤ 0: the solids meet).
#include <cstddef>

#include "cdecom/arm.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/io/arm_description.h"

#include <cstdint>
#include <vector>

namespace cdecom {

struct SelfOracleOptions {
  double h = 2e-2;              // initial piece length relative to L
  double tolerance_abs = 1e-9;  // refine until hi − lo ≤ tolerance_abs·L + tolerance_rel·|hi|
  double tolerance_rel = 1e-6;
  std::size_t max_items = 400000;  // bisections; then UNRESOLVED if undecided
};

struct SelfOracleResult {
  Verdict verdict = Verdict::unresolved;
  double lo = 0, hi = 0;  // certified bracket on the signed clearance c (+inf when no pair counts)
  // Flat caps: an attained value of the round-capped counted pieces' clearance, so [lo, round_hi]
  // brackets that (the flat lower bound); equal to hi for round caps. A flat pair whose round
  // bracket straddles 0 while no flat point pair is found inside both solids stays UNRESOLVED.
  double round_hi = 0;
  std::size_t samples = 0;
};

// Validates the arm (InputError). Deterministic.
SelfOracleResult self_oracle(const Arm& arm, CapModel caps, const SelfOracleOptions& options = {});

// Near-contact set for self-collision: candidate k is random_configurations(arm, 1, seed_k); along
// t ↦ (all curvatures × t), t ∈ [0, 1] (t = 0 is straight: free), a candidate whose exact self
// clearance (core's SelfDistance::clearance) is ≤ 0 at t = 1 is bisected until the clearance lies
// in [band/1000, band] (even k, just free) or [−band, −band/1000] (odd k, just colliding), band in
// metres. The set is only input: validate labels it with the oracle. Order: free, then colliding.
std::vector<Arm> self_near_contact_configurations(const ArmDescription& arm, CapModel caps, std::size_t count,
                                                  double band, std::uint64_t seed);

}  // namespace cdecom
