// Distance from a point to a sub-arc backbone: the centre-free formula of design note §2
// ("Stable point–sub-arc distance"). No 1/κ, so κ = 0 and tiny κ take the same path.
#include "cdecom/distance/point_subarc.h"

#include <cmath>

#include "subarc_point.h"

namespace cdecom {

PointSubArcResult distance_point_subarc(const Vec3& p, const SubArc& arc) {
  const detail::NearestOnSubArc n = detail::nearest_on_subarc(p, arc);
  PointSubArcResult r;
  r.distance = n.distance;
  r.on_arc = n.on_arc;
  r.sigma = n.interior ? detail::sigma_on_circle(n.q, arc) : n.end_sigma;
  return r;
}

}  // namespace cdecom
