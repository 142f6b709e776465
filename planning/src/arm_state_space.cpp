#include "cdecom/planning/arm_state_space.h"

#include <cmath>

#include "cdecom/error.h"

namespace cdecom::planning {

namespace ob = ompl::base;

std::shared_ptr<ob::RealVectorStateSpace> make_arm_state_space(const ArmDescription& arm) {
  const std::size_t n = arm.sections.size();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(3 * n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(3 * n));
  const double pi = std::acos(-1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const SectionShape& s = arm.sections[i];
    if (!s.length_min || !s.length_max || !s.curvature_max)
      throw InputError(arm.name + ": sections[" + std::to_string(i) +
                       "]: planning needs length_min, length_max and curvature_max (the state space's ranges)");
    bounds.setLow(static_cast<unsigned>(3 * i), -*s.curvature_max);
    bounds.setHigh(static_cast<unsigned>(3 * i), *s.curvature_max);
    bounds.setLow(static_cast<unsigned>(3 * i + 1), *s.length_min);
    bounds.setHigh(static_cast<unsigned>(3 * i + 1), *s.length_max);
    bounds.setLow(static_cast<unsigned>(3 * i + 2), -pi);
    bounds.setHigh(static_cast<unsigned>(3 * i + 2), pi);
  }
  space->setBounds(bounds);
  return space;
}

Arm state_to_arm(const ob::State* state, const ArmDescription& arm) {
  const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  Arm q;
  q.sections.resize(arm.sections.size());
  for (std::size_t i = 0; i < arm.sections.size(); ++i)
    q.sections[i] = Section{v->values[3 * i], v->values[3 * i + 1], v->values[3 * i + 2], arm.sections[i].radius};
  return q;
}

void arm_to_state(const Arm& q, ob::State* state) {
  auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  for (std::size_t i = 0; i < q.sections.size(); ++i) {
    v->values[3 * i] = q.sections[i].kappa;
    v->values[3 * i + 1] = q.sections[i].s;
    v->values[3 * i + 2] = q.sections[i].phi;
  }
}

void require_in_bounds(const Arm& q, const ob::RealVectorStateSpace& space, const std::string& what) {
  const ob::RealVectorBounds& b = space.getBounds();
  if (q.sections.size() * 3 != space.getDimension())
    throw InputError(what + ": has " + std::to_string(q.sections.size()) + " sections, the arm has " +
                     std::to_string(space.getDimension() / 3));
  static const char* names[] = {"kappa", "s", "phi"};
  for (std::size_t d = 0; d < space.getDimension(); ++d) {
    const Section& s = q.sections[d / 3];
    const double x = d % 3 == 0 ? s.kappa : d % 3 == 1 ? s.s : s.phi;
    if (x < b.low[d] || x > b.high[d])
      throw InputError(what + ": " + names[d % 3] + std::to_string(d / 3 + 1) + " = " + std::to_string(x) +
                       " is outside the arm's range [" + std::to_string(b.low[d]) + ", " + std::to_string(b.high[d]) +
                       "]");
  }
}

}  // namespace cdecom::planning
