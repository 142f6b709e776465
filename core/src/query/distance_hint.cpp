// distance() seeded with the previous witness triangle (temporal coherence).
#include "cdecom/query/distance_hint.h"

#include "surface_search.h"

namespace cdecom {

ArmMeshDistance distance_from_hint(const PreparedArm& arm, const ExactObject& object, int hint_triangle,
                                   const QueryOptions& options) {
  return detail::distance_search(arm, object, options, hint_triangle);
}

}  // namespace cdecom
