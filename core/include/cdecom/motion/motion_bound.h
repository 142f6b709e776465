#pragma once
// The motion bound of motion-and-planning.md §2: for the straight motion q(τ) = q0 + τ·(q1 − q0)
// in (κ, s, φ) per section (φ on the real line, not wrapped; radii and base fixed), every material
// point of the arm solid moves at speed ≤ M over τ ∈ [0, 1], so H(S(τ), S(τ')) ≤ M·|τ − τ'| and
// the clearance d(τ) is M-Lipschitz in τ. Valid for both cap models (round: offsets ≤ w about any
// backbone point, which covers the end balls).
#include "cdecom/arm.h"

namespace cdecom {

// Throws InputError unless q0 and q1 are one arm at two configurations (same section count, radii
// and base pose) and both are valid solids for `caps` (validate_arm). With flat caps |κ|·w < 1 at
// both ends implies it along the motion (|κ(τ)| ≤ max of the ends).
void validate_motion(const Arm& q0, const Arm& q1, CapModel caps);

// q(τ) in `out` (reusing its storage): κ, s, φ linear in τ; w and base from q0.
void interpolate(const Arm& q0, const Arm& q1, double tau, Arm& out);
Arm interpolate(const Arm& q0, const Arm& q1, double tau);

// M(q0, q1) = Σ_p B_p·|Δq_p| of §2, with s_j and |κ_i| at their larger end values:
//   B(φ_i) = R_i,  B(s_i) = 1 + |κ_i|·max(w_i, R_{i+1}),  B(κ_i) = s_i²/2 + s_i·max(w_i, R_{i+1}),
//   R_i = Σ_{j≥i} s_j + max_{j≥i} w_j,  R_{n+1} = 0.
// For a sub-motion [a, b] pass q(a), q(b): the result is then already the bound on [a, b].
// Precondition: same section count (validate_motion).
double motion_bound(const Arm& q0, const Arm& q1);

}  // namespace cdecom
