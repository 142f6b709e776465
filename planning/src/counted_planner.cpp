#include "cdecom/planning/counted_planner.h"

namespace cdecom::planning {

namespace ob = ompl::base;

CountedPlanner::CountedPlanner(ob::PlannerPtr inner, std::shared_ptr<CheckCounters> counters)
    : ob::Planner(inner->getSpaceInformation(), inner->getName()),
      inner_(std::move(inner)),
      counters_(std::move(counters)) {
  specs_ = inner_->getSpecs();
  params_ = inner_->params();  // so the log records the planner's configuration
  plannerProgressProperties_ = inner_->getPlannerProgressProperties();
}

ob::PlannerStatus CountedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  counters_->reset();
  const ob::PlannerStatus status = inner_->solve(ptc);
  at_solve_end_ = *counters_;
  return status;
}

void CountedPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  inner_->setProblemDefinition(pdef);
}

void CountedPlanner::clear() {
  ob::Planner::clear();
  inner_->clear();
  at_solve_end_ = CheckCounters{};
}

void CountedPlanner::clearQuery() {
  ob::Planner::clearQuery();
  inner_->clearQuery();
}

void CountedPlanner::getPlannerData(ob::PlannerData& data) const { inner_->getPlannerData(data); }

void CountedPlanner::setup() {
  ob::Planner::setup();
  inner_->setup();
}

void CountedPlanner::checkValidity() { inner_->checkValidity(); }

}  // namespace cdecom::planning
