#pragma once
// Certification of a returned path (issue 12 item 5, motion-and-planning.md §3): every edge
// q_k → q_{k+1} re-checked by the certified motion test; the path is *correct* only if every edge
// is certified free. A budget-exhausted edge counts as not certified (conservative).
#include <cstddef>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/planning/checks.h"
#include "cdecom/query/arm_mesh.h"

namespace cdecom::planning {

struct PathCertificate {
  bool correct = false;
  std::size_t edges = 0;
  std::size_t colliding_edges = 0;  // edges not certified free (all edges are checked)
  long first_colliding_edge = -1;   // 0-based: the edge from path[k] to path[k+1]
  double witness_tau = -1;          // on that edge: a τ where the arm touches the object (or itself)
  bool self = false;                // that witness is a self-collision (checks.self_collision)
  bool exhausted = false;           // some edge spent its budget (counted as colliding)
  double clearance_bound = 0;       // correct: a certified lower bound on the clearance along the path
                                    // (with self-collision: on min(object clearance, self gap / 2))
  std::size_t queries = 0;          // exact distance queries
  double seconds = 0;
};

// A one-state path is certified by an exact collision query of that state.
PathCertificate certify_path(const std::vector<Arm>& path, CapModel caps, const ExactObject& object,
                             const PlanningChecks& checks = {});

}  // namespace cdecom::planning
