#pragma once
// What the planning layer checks, stated once so the tables can say it (motion-and-planning.md §4,
// §5): the environment always, with the chosen method; self-collision between the arm's sections
// when asked, always by the exact self query (query/self_collision.h) whatever the method, as
// `cdecom check --self-collision` does: the baselines have no self test of their own, so the
// comparison between methods stays one of environment checks.
#include <cstddef>
#include <string>

namespace cdecom::planning {

struct PlanningChecks {
  bool self_collision = false;
  std::string self_collision_column() const { return self_collision ? "on" : "off"; }
};


// Work done by the collision checking of one planning run (reset before each run).
struct CheckCounters {
  std::size_t state_checks = 0;   // StateValidityChecker calls (isValid, clearance)
  double state_seconds = 0;       // time inside them
  std::size_t motion_checks = 0;  // certified motion checks (MotionValidator calls)
  std::size_t motion_queries = 0; // exact distance queries inside them
  double motion_seconds = 0;      // time inside them
  void reset() { *this = CheckCounters{}; }
  double seconds() const { return state_seconds + motion_seconds; }
};

}  // namespace cdecom::planning
