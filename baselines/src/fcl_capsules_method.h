#pragma once
// fcl-capsules:K — each section as K FCL capsules of the section's radius w on its chord polyline
// (K + 1 backbone points at equal arc length), against the object's BVHModel<OBBRSS> built once.
//
// How far it is from the exact solid (derivation in baselines/README.md), per section with bend
// θ = |κ|·s and sagitta h = (1 − cos(θ/2K))/|κ| ≈ |κ|·s²/(8K²):
//  - the chord axis cuts inside the arc by up to h, so the chain under-covers the outside of the
//    bend by up to h and over-covers the inside by up to h: |d_capsules − d_round| ≤ max_i h_i;
//  - the capsule ends are round: against flat caps (the default solid) the tip and the base bulge
//    by up to w, and a joint by up to the larger radius: d_flat − max w − max h ≤ d_capsules ≤ d_flat + max h.
// Capsule–triangle tests see the object's surface only: a capsule wholly inside a closed object is
// not reported as colliding.
#include <memory>
#include <string>

#include "cdecom/methods/method.h"

namespace cdecom {

struct MethodSpec;  // method_factories.h

// MethodFactory for "fcl-capsules:K" (K ≥ 1). InputError for "fcl-capsules" without K.
std::unique_ptr<Method> make_fcl_capsules_method(const MethodSpec& spec, CapModel caps);

}  // namespace cdecom
