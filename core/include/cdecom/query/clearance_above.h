#pragma once
// Early-exit lower-bound query (design note §4.5, for motion checks and planners): is the arm's
// clearance to the object above t? Decided by the same best-first search as distance(), which stops
// at the first (section, triangle) pair at clearance ≤ t, or as soon as every remaining tree node's
// lower bound exceeds t; far cheaper than the distance when the answer is "no" early or the bound
// prunes the whole tree.
#include "cdecom/query/arm_mesh.h"

namespace cdecom {

// True iff distance(arm, object, options).distance > t, exactly (the same per-pair clearances and
// the same ε rule: a separation ≤ ε counts as contact, distance 0). t < 0 gives true; t NaN throws
// InputError.
bool clearance_above(const PreparedArm& arm, const ExactObject& object, double t, const QueryOptions& options = {});
bool clearance_above(const Arm& arm, CapModel caps, const ExactObject& object, double t,
                     const QueryOptions& options = {});

}  // namespace cdecom
