#pragma once
// Seeded motion sets for the motion benchmark (issue 10 item 5), regenerated from (arm, seed):
//   random   q0 random in the arm's ranges, q1 = q0 + a step of up to `fraction` of each range per
//            parameter (κ, s clamped to their ranges; φ unwrapped). fraction 0.2: short; 1: long.
//   thin     random short motions kept when both ends are free and the motion collides (found by the
//            certified test of §3), i.e. the collision lies strictly between the end states.
//   grazing  pairs near the free/colliding boundary: a thin motion (q0, q1) with every section
//            length scaled by t (t = 0.05 free, t = 1 colliding) is bisected in t until the lengths
//            of the bracket's two motions differ by less than band (1e-4 m), and the
//            free and colliding motions of the last bracket are both kept (free first), only when
//            the colliding motion's end states are free (its contact lies inside the motion). The
//            two are that close, so the free one's clearance and the colliding one's penetration
//            are both expected of the order of band (the ground truth, not this construction, decides).
// The labels these constructions suggest are not the ground truth: that is motion_oracle.h.
#include <cstdint>
#include <utility>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/query/arm_mesh.h"

namespace cdecom {

using Motion = std::pair<Arm, Arm>;

std::vector<Motion> random_motions(const ArmDescription& arm, std::size_t count, std::uint64_t seed, double fraction);

// Up to `count` thin-object motions from at most `candidates` candidates (fewer if rare).
std::vector<Motion> thin_motions(const ArmDescription& arm, const ExactObject& object, CapModel caps,
                                 std::size_t count, std::uint64_t seed, std::size_t candidates);

// Up to `count` grazing motions (an even number: free, colliding, free, colliding, ...).
std::vector<Motion> grazing_motions(const ArmDescription& arm, const ExactObject& object, CapModel caps,
                                    std::size_t count, std::uint64_t seed, double band = 1e-4);

}  // namespace cdecom
