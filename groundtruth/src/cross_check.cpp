// §5 "Independent cross-check": mesh-surface lattice sampling with the exact point–solid distance.
#include "cdecom/groundtruth/cross_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cdecom/distance/point_solid.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/query/point_in_mesh.h"

namespace cdecom {

CrossCheckResult cross_check_surface_sampling(const TriangleMesh& object, bool closed, const Arm& arm, CapModel caps,
                                              double g) {
  validate_arm(arm, caps);
  const std::vector<SubArc> arcs = make_subarcs(arm, forward_kinematics(arm));
  CrossCheckResult r;
  r.rho = g / std::sqrt(3.0);
  if (closed && point_in_closed_mesh(arm.base.translation(), object)) {
    r.verdict = Verdict::collide;
    r.contained = true;
    return r;
  }
  double D = std::numeric_limits<double>::infinity();
  for (const auto& t : object.triangles) {
    const Vec3 &a = object.vertices[t[0]], &b = object.vertices[t[1]], &c = object.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    // n sub-divisions per edge: every lattice sub-triangle has edges ≤ longest/n ≤ g.
    const int n = std::max(1, static_cast<int>(std::ceil(longest / g)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 p = a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a);
        D = std::min(D, std::max(0.0, signed_distance_point_arm(p, arcs, caps).signed_distance));
        ++r.samples;
      }
  }
  r.hi = D;
  r.lo = std::max(0.0, D - r.rho);
  r.verdict = D == 0 ? Verdict::collide : D > r.rho ? Verdict::free : Verdict::unresolved;
  return r;
}

}  // namespace cdecom
