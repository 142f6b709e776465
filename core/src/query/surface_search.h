#pragma once
// Internal to the whole-arm queries (not installed): the clearance search that distance() and
// clearance_above() share (design note §4.4 per-pair clearances, §4.5 best-first traversal).
#include <limits>

#include "cdecom/query/arm_mesh.h"

namespace cdecom::detail {

struct SurfaceBest {
  double clearance = std::numeric_limits<double>::infinity();
  int section = -1, triangle = -1;
  Vec3 on_arm = Vec3::Zero(), on_object = Vec3::Zero();
  int kernel_pairs = 0;  // (sub-arc, triangle) pairs given to the kernel so far
};

// Smallest (section, triangle) clearance below `start` (kept at `start`, section −1, when none is):
// best-first over the object tree, pruning every node and pair whose lower bound is ≥ the best so
// far. Stops at a contact (≤ ε = contact_tolerance); with stop_below_start also at the first pair
// found below `start`, which then need not be the smallest. Surfaces only (no containment).
// seed_triangle (an index into object.mesh.triangles, or −1) is evaluated first (temporal coherence).
SurfaceBest surface_search(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options,
                           double start, bool stop_below_start, int seed_triangle = -1);

// distance() with an optional seed triangle: containment, the surface search, the ε rule.
ArmMeshDistance distance_search(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options,
                                int seed_triangle);

// For a closed object with options.containment: is the arm's base point inside it (§5)?
bool inside_closed(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options);

}  // namespace cdecom::detail
