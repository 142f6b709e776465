#include "cdecom/planning/method_validity_checker.h"

#include <chrono>

#include "cdecom/error.h"
#include "cdecom/planning/arm_state_space.h"
#include "cdecom/query/self_collision.h"

namespace cdecom::planning {

namespace {
using Clock = std::chrono::steady_clock;
}

MethodValidityChecker::MethodValidityChecker(const ompl::base::SpaceInformationPtr& si, ArmDescription arm,
                                             std::unique_ptr<Method> method, CapModel caps, PlanningChecks checks,
                                             std::shared_ptr<CheckCounters> counters)
    : ompl::base::StateValidityChecker(si),
      arm_(std::move(arm)),
      caps_(caps),
      method_(std::move(method)),
      checks_(checks),
      counters_(std::move(counters)) {
  specs_.clearanceComputationType = method_->name().rfind("exact", 0) == 0
                                        ? ompl::base::StateValidityCheckerSpecs::EXACT
                                        : ompl::base::StateValidityCheckerSpecs::NONE;
}

bool MethodValidityChecker::isValid(const ompl::base::State* state) const {
  const auto t0 = Clock::now();
  const Arm arm = state_to_arm(state, arm_);
  method_->set_configuration(arm);
  const bool valid = !method_->collide() && self_free(arm);
  counters_->state_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  ++counters_->state_checks;
  return valid;
}

bool MethodValidityChecker::isValid(const ompl::base::State* state, double& dist) const {
  const auto t0 = Clock::now();
  const Arm arm = state_to_arm(state, arm_);
  method_->set_configuration(arm);
  const bool valid = !method_->collide() && self_free(arm);
  dist = 0;
  if (valid)
    if (const std::optional<double> d = method_->distance()) dist = *d;
  counters_->state_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  ++counters_->state_checks;
  return valid;
}

bool MethodValidityChecker::self_free(const Arm& arm) const {
  if (!checks_.self_collision) return true;
  prepare_arm(arm, caps_, prepared_);
  return !self_collide(prepared_);
}

// Not counted: OMPL's Benchmark asks every path state's clearance after the run (PathGeometric::
// clearance), which is reporting, not planning. 0 (OMPL's "unknown") for methods without a distance.
double MethodValidityChecker::clearance(const ompl::base::State* state) const {
  method_->set_configuration(state_to_arm(state, arm_));
  return method_->distance().value_or(0.0);
}

}  // namespace cdecom::planning
