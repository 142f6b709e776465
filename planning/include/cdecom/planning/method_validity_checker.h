#pragma once
// Any collision method (make_method spec) as OMPL's StateValidityChecker (motion-and-planning.md
// §5). Methods with a distance (exact) also give clearance(); the others report 0 there, OMPL's
// "unknown". Not thread-safe (a Method keeps its configuration): one planner thread per checker.
#include <ompl/base/StateValidityChecker.h>

#include <memory>

#include "cdecom/io/arm_description.h"
#include "cdecom/methods/method.h"
#include "cdecom/planning/checks.h"
#include "cdecom/query/arm_mesh.h"

namespace cdecom::planning {

class MethodValidityChecker : public ompl::base::StateValidityChecker {
 public:
  // The method must already be prepared (prepare_arm, prepare) for the scene.
  // caps: the solid of the self-collision test (checks.self_collision), the method's own.
  MethodValidityChecker(const ompl::base::SpaceInformationPtr& si, ArmDescription arm, std::unique_ptr<Method> method,
                        CapModel caps, PlanningChecks checks, std::shared_ptr<CheckCounters> counters);
  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const ompl::base::State* state, double& dist) const override;
  double clearance(const ompl::base::State* state) const override;
  const Method& method() const { return *method_; }

 private:
  bool self_free(const Arm& arm) const;  // true when self-collision is not checked

  ArmDescription arm_;
  CapModel caps_;
  std::unique_ptr<Method> method_;
  mutable PreparedArm prepared_;  // scratch of the self test
  PlanningChecks checks_;
  std::shared_ptr<CheckCounters> counters_;
};

}  // namespace cdecom::planning
