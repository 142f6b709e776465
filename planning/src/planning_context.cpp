#include "cdecom/planning/planning_context.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cstdlib>

#include "cdecom/error.h"
#include "cdecom/methods/method.h"
#include "cdecom/planning/arm_state_space.h"
#include "cdecom/planning/certified_motion_validator.h"
#include "cdecom/planning/method_validity_checker.h"

namespace cdecom::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = {"RRTConnect", "RRTstar", "PRM", "BITstar", "KPIECE1"};
  return names;
}

void require_planner_name(const std::string& name) {
  for (const std::string& n : planner_names())
    if (n == name) return;
  std::string known;
  for (const std::string& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("planner: unknown planner '" + name + "' (known: " + known + ")");
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  require_planner_name(name);
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "BITstar") return std::make_shared<og::BITstar>(si);
  return std::make_shared<og::KPIECE1>(si);
}

std::unique_ptr<PlanningContext> make_planning_context(const Scene& scene, const std::string& method_spec,
                                                       const std::string& motion_spec, CapModel caps,
                                                       const PlanningChecks& checks) {
  auto c = std::make_unique<PlanningContext>();
  c->scene = scene;
  c->caps = caps;
  c->checks = checks;
  c->method_spec = method_spec;
  c->motion_spec = motion_spec;
  const bool certified = motion_spec == "certified";
  if (!certified) {
    const std::string prefix = "ompl-discrete:";
    if (motion_spec.rfind(prefix, 0) != 0)
      throw InputError("motion: unknown motion validator '" + motion_spec + "' (certified, ompl-discrete:R)");
    const std::string r = motion_spec.substr(prefix.size());
    char* end = nullptr;
    c->resolution = std::strtod(r.c_str(), &end);
    if (r.empty() || *end != '\0' || !(c->resolution > 0 && c->resolution <= 1))
      throw InputError("motion: '" + motion_spec + "': R must be a number in (0, 1]");
  } else if (method_spec != "exact") {
    throw InputError("motion: certified needs --method exact (it is built on exact clearances), not '" + method_spec +
                     "'");
  }
  for (std::size_t i = 0; i < scene.arm.sections.size(); ++i) {
    const SectionShape& s = scene.arm.sections[i];
    if (caps == CapModel::flat && s.curvature_max && *s.curvature_max * s.radius >= 1)
      throw InputError(scene.arm.name + ": sections[" + std::to_string(i) +
                       "]: curvature_max * radius must be < 1 for flat caps");
  }
  std::unique_ptr<Method> method = make_method(method_spec, caps);
  method->prepare_arm(scene.arm);
  method->prepare(scene.object);
  c->exact = prepare_object(scene.object);
  c->space = make_arm_state_space(scene.arm);
  c->setup = std::make_unique<og::SimpleSetup>(c->space);
  const ob::SpaceInformationPtr& si = c->setup->getSpaceInformation();
  si->setStateValidityChecker(
      std::make_shared<MethodValidityChecker>(si, scene.arm, std::move(method), caps, checks, c->counters));
  if (certified) {
    si->setMotionValidator(
        std::make_shared<CertifiedMotionValidator>(si, scene.arm, caps, c->exact, checks, c->counters));
  } else {
    si->setStateValidityCheckingResolution(c->resolution);  // OMPL's DiscreteMotionValidator (default)
  }
  return c;
}

PlanningContext::Endpoints PlanningContext::set_problem(const Arm& start, const Arm& goal) {
  require_in_bounds(start, *space, "start");
  require_in_bounds(goal, *space, "goal");
  // The reference first: a one-state path is certified by one exact collision query.
  if (!certify_path({start}, caps, exact, checks).correct)
    throw InputError("start: collides in the scene (exact reference)");
  if (!certify_path({goal}, caps, exact, checks).correct)
    throw InputError("goal: collides in the scene (exact reference)");
  ob::ScopedState<> s(space), g(space);
  arm_to_state(start, s.get());
  arm_to_state(goal, g.get());
  setup->setStartAndGoalStates(s, g);
  setup->setup();
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  const Endpoints ends = !si->isValid(s.get())   ? Endpoints::start_rejected
                         : !si->isValid(g.get()) ? Endpoints::goal_rejected
                                                 : Endpoints::accepted;
  counters->reset();
  return ends;
}

std::vector<Arm> PlanningContext::path_states(const og::PathGeometric& path) const {
  std::vector<Arm> out;
  for (std::size_t k = 0; k < path.getStateCount(); ++k) out.push_back(state_to_arm(path.getState(k), scene.arm));
  return out;
}

PathCertificate PlanningContext::certify(const og::PathGeometric& path) const {
  return certify_path(path_states(path), caps, exact, checks);
}

}  // namespace cdecom::planning
