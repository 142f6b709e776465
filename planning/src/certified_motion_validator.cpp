#include "cdecom/planning/certified_motion_validator.h"

#include <ompl/base/SpaceInformation.h>

#include <chrono>

#include "cdecom/planning/arm_state_space.h"

namespace cdecom::planning {

CertifiedMotionValidator::CertifiedMotionValidator(const ompl::base::SpaceInformationPtr& si, ArmDescription arm,
                                                   CapModel caps, const ExactObject& object, PlanningChecks checks,
                                                   std::shared_ptr<CheckCounters> counters)
    : ompl::base::MotionValidator(si),
      arm_(std::move(arm)),
      caps_(caps),
      object_(object),
      checks_(checks),
      counters_(std::move(counters)) {
}

MotionCheckResult CertifiedMotionValidator::check(const Arm& q0, const Arm& q1) const {
  const auto t0 = std::chrono::steady_clock::now();
  MotionCheckOptions options;
  options.self_collision = checks_.self_collision;
  MotionCheckResult r = check_motion(q0, q1, caps_, object_, options);
  counters_->motion_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++counters_->motion_checks;
  counters_->motion_queries += r.queries;
  return r;
}

bool CertifiedMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const bool free = !check(state_to_arm(s1, arm_), state_to_arm(s2, arm_)).collision;
  if (free)
    ++valid_;
  else
    ++invalid_;
  return free;
}

bool CertifiedMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                           std::pair<ompl::base::State*, double>& lastValid) const {
  const Arm q0 = state_to_arm(s1, arm_), q1 = state_to_arm(s2, arm_);
  const MotionCheckResult r = check(q0, q1);
  if (!r.collision) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // The state at τ*/2 is used only if the motion up to it is certified free (one more check).
  const double t = 0.5 * std::max(0.0, r.witness_tau);
  bool partial = false;
  if (t > 0) {
    ompl::base::State* mid = si_->allocState();
    si_->getStateSpace()->interpolate(s1, s2, t, mid);
    partial = !check(q0, state_to_arm(mid, arm_)).collision;
    if (lastValid.first != nullptr) si_->copyState(lastValid.first, partial ? mid : s1);
    si_->freeState(mid);
  } else if (lastValid.first != nullptr) {
    si_->copyState(lastValid.first, s1);
  }
  lastValid.second = partial ? t : 0.0;
  return false;
}

}  // namespace cdecom::planning
