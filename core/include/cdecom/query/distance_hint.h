#pragma once
// Temporal coherence for sequences of nearby configurations (planners, motion checks; design note
// §4.5 best-first search): start the distance search from the previous answer's triangle, whose
// clearance is usually close to the new minimum and so prunes most of the tree from the start.
#include "cdecom/query/arm_mesh.h"

namespace cdecom {

// Exactly distance(arm, object, options)'s distance and collision verdict; the closest pair may be
// another one at the same distance. hint_triangle: the previous result's `triangle` (−1, or out of
// range, means none: then this is distance()).
ArmMeshDistance distance_from_hint(const PreparedArm& arm, const ExactObject& object, int hint_triangle,
                                   const QueryOptions& options = {});

}  // namespace cdecom
