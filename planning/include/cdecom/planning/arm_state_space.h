#pragma once
// The planning state space (motion-and-planning.md §5): 3n reals (κ_i, s_i, φ_i per section, the
// order of the configuration tables) with the arm's ranges, κ ∈ [−κmax, κmax], s ∈ [s_min, s_max],
// φ ∈ [−π, π] (φ on the real line, not wrapped, as in the motion check of §2). OMPL's Euclidean
// metric on these coordinates is the metric of motion_method.h (ℓ = 1 m).
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"

namespace cdecom::planning {

// Throws InputError when a section lacks length_min, length_max or curvature_max.
std::shared_ptr<ompl::base::RealVectorStateSpace> make_arm_state_space(const ArmDescription& arm);

// State ↔ arm configuration (w from the description).
Arm state_to_arm(const ompl::base::State* state, const ArmDescription& arm);
void arm_to_state(const Arm& q, ompl::base::State* state);

// Throws InputError naming `what` when q is outside the space's bounds.
void require_in_bounds(const Arm& q, const ompl::base::RealVectorStateSpace& space, const std::string& what);

}  // namespace cdecom::planning
