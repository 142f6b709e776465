#pragma once
// OMPL MotionValidator by the certified test of motion-and-planning.md §3 (core's check_motion):
// a motion it accepts is free (environment; self-collision joins through PlanningChecks when it
// exists). A motion whose check spends its query budget counts as colliding, the conservative answer.
#include <ompl/base/MotionValidator.h>

#include <memory>

#include "cdecom/io/arm_description.h"
#include "cdecom/motion/certified_motion.h"
#include "cdecom/planning/checks.h"

namespace cdecom::planning {

class CertifiedMotionValidator : public ompl::base::MotionValidator {
 public:
  // `object` must outlive the validator.
  CertifiedMotionValidator(const ompl::base::SpaceInformationPtr& si, ArmDescription arm, CapModel caps,
                           const ExactObject& object, PlanningChecks checks, std::shared_ptr<CheckCounters> counters);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  // On a collision at witness τ*, lastValid is the state at τ*/2 if the motion up to there is
  // certified free, else s1 (τ = 0): never a state the certified test has not cleared.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  MotionCheckResult check(const Arm& q0, const Arm& q1) const;
  ArmDescription arm_;
  CapModel caps_;
  const ExactObject& object_;
  PlanningChecks checks_;
  std::shared_ptr<CheckCounters> counters_;
};

}  // namespace cdecom::planning
