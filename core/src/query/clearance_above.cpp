// Clearance above a threshold: distance()'s search started at the threshold (§4.5 lower bounds).
#include "cdecom/query/clearance_above.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cdecom/error.h"
#include "surface_search.h"

namespace cdecom {

bool clearance_above(const PreparedArm& arm, const ExactObject& object, double t, const QueryOptions& options) {
  if (std::isnan(t)) throw InputError("clearance_above: the threshold t is NaN");
  if (t < 0) return true;  // distance() is never negative
  if (std::isinf(t)) return false;  // nor above +inf (an empty object gives exactly +inf)
  // distance() reports 0 for a clearance c ≤ ε and c otherwise, so distance > t ⇔ c > max(t, ε)
  // (t ≥ 0). The search starts just above that cut: a pair is offered iff its clearance is ≤ it.
  const double cut = std::max(t, contact_tolerance(arm, object));
  if (detail::inside_closed(arm, object, options)) return false;
  const double start = std::nextafter(cut, std::numeric_limits<double>::infinity());
  return !(detail::surface_search(arm, object, options, start, true).clearance < start);
}

bool clearance_above(const Arm& arm, CapModel caps, const ExactObject& object, double t,
                     const QueryOptions& options) {
  thread_local PreparedArm prepared;
  prepare_arm(arm, caps, prepared);
  return clearance_above(prepared, object, t, options);
}

}  // namespace cdecom
