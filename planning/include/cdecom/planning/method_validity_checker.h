#pragma once
// Any collision method (make_method spec) as OMPL's StateValidityChecker (motion-and-planning.md
// §5). Methods with a distance (exact) also give clearance(); the others report 0 there, OMPL's
// "unknown". Not thread-safe (a Method keeps its configuration): one planner thread per checker.
#include <ompl/base/StateValidityChecker.h>

#include <memory>

#include "cdecom/io/arm_description.h"
#include "cdecom/methods/method.h"
#include "cdecom/planning/checks.h"

namespace cdecom::planning {

class MethodValidityChecker : public ompl::base::StateValidityChecker {
 public:
  // The method must already be prepared (prepare_arm, prepare) for the scene.
  MethodValidityChecker(const ompl::base::SpaceInformationPtr& si, ArmDescription arm, std::unique_ptr<Method> method,
                        PlanningChecks checks, std::shared_ptr<CheckCounters> counters);
  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const ompl::base::State* state, double& dist) const override;
  double clearance(const ompl::base::State* state) const override;
  const Method& method() const { return *method_; }

 private:
  ArmDescription arm_;
  std::unique_ptr<Method> method_;
  PlanningChecks checks_;
  std::shared_ptr<CheckCounters> counters_;
};

}  // namespace cdecom::planning
