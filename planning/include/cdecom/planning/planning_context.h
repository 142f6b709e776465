#pragma once
// One planning set-up (motion-and-planning.md §5): a scene, a collision method as the state
// validity checker (any make_method spec), and a motion validator:
//   certified           the certified test of §3 (needs --method exact: it uses exact clearances)
//   ompl-discrete:R     OMPL's DiscreteMotionValidator with longestValidSegmentFraction R ∈ (0, 1]:
//                       states at most R·(the space's maximum extent) apart. Unlike check-motion's
//                       discrete:R (a fraction of each motion's own length), this is OMPL's setting.
// Planners: RRTConnect, RRTstar, PRM, BITstar, KPIECE1 (OMPL 1.5 defaults, range included).
#include <ompl/base/Planner.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <string>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/scene.h"
#include "cdecom/planning/checks.h"
#include "cdecom/planning/path_certification.h"
#include "cdecom/query/arm_mesh.h"

namespace cdecom::planning {

// The planner names make_planner accepts, in the benchmark's order.
const std::vector<std::string>& planner_names();
// Throws InputError for an unknown name (listing the known ones).
void require_planner_name(const std::string& name);
ompl::base::PlannerPtr make_planner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

struct PlanningContext {
  Scene scene;
  CapModel caps = CapModel::flat;
  PlanningChecks checks;
  std::string method_spec, motion_spec;
  double resolution = 0;  // ompl-discrete:R only
  ExactObject exact;      // for the certified validator and for certification (every method)
  std::shared_ptr<CheckCounters> counters = std::make_shared<CheckCounters>();
  std::shared_ptr<ompl::base::RealVectorStateSpace> space;
  std::unique_ptr<ompl::geometric::SimpleSetup> setup;

  // Which end of a problem this context's validity checker rejects. A problem must be free by the
  // exact reference (InputError otherwise: bad input); a conservative method (an octree, inflated
  // capsules) may still reject one end, which is a result, not bad input: it cannot plan that problem.
  enum class Endpoints { accepted, start_rejected, goal_rejected };
  // Start and goal (InputError naming `start` or `goal` when outside the ranges or colliding by the
  // exact reference, self-collision included when checks say so).
  [[nodiscard]] Endpoints set_problem(const Arm& start, const Arm& goal);
  std::vector<Arm> path_states(const ompl::geometric::PathGeometric& path) const;
  PathCertificate certify(const ompl::geometric::PathGeometric& path) const;
};

// Throws InputError for a bad method or motion spec (certified without exact, R outside (0, 1]),
// an arm without ranges, or ranges with |κ|·w ≥ 1 for flat caps.
std::unique_ptr<PlanningContext> make_planning_context(const Scene& scene, const std::string& method_spec,
                                                       const std::string& motion_spec, CapModel caps,
                                                       const PlanningChecks& checks = {});

}  // namespace cdecom::planning
