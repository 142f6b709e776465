#pragma once
// Distance from a point to a sub-arc's backbone (|θℓ| ≤ π/2), the stable centre-free formula of
// design note §2 "Stable point–sub-arc distance". Exact for every κ including 0.
#include "cdecom/kinematics/subarc.h"

namespace cdecom {

struct PointSubArcResult {
  double distance = 0;
  double sigma = 0;  // arc length of the closest backbone point from the sub-arc start, in [0, ℓ]
  Vec3 on_arc = Vec3::Zero();
};

PointSubArcResult distance_point_subarc(const Vec3& p, const SubArc& arc);

}  // namespace cdecom
