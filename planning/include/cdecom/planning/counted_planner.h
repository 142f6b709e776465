#pragma once
// A planner wrapped so the checking work of its solve() alone is recorded: OMPL's Benchmark checks
// the returned path again (PathGeometric::check) and asks clearances before its post-run event, and
// those checks must not count as the planner's. The wrapper forwards everything to the planner and
// copies CheckCounters when solve() returns.
#include <ompl/base/Planner.h>

#include <memory>

#include "cdecom/planning/checks.h"

namespace cdecom::planning {

class CountedPlanner : public ompl::base::Planner {
 public:
  CountedPlanner(ompl::base::PlannerPtr inner, std::shared_ptr<CheckCounters> counters);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  void clear() override;
  void clearQuery() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setup() override;
  void checkValidity() override;
  const CheckCounters& solve_counters() const { return at_solve_end_; }
  const ompl::base::PlannerPtr& inner() const { return inner_; }

 private:
  ompl::base::PlannerPtr inner_;
  std::shared_ptr<CheckCounters> counters_;
  CheckCounters at_solve_end_;
};

}  // namespace cdecom::planning
