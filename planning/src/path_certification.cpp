#include "cdecom/planning/path_certification.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "cdecom/error.h"
#include "cdecom/motion/certified_motion.h"
#include "cdecom/query/self_collision.h"

namespace cdecom::planning {

PathCertificate certify_path(const std::vector<Arm>& path, CapModel caps, const ExactObject& object,
                             const PlanningChecks& checks) {
  if (path.empty()) throw InputError("certify_path: the path has no states");
  const auto t0 = std::chrono::steady_clock::now();
  PathCertificate c;
  c.edges = path.size() - 1;
  double bound = std::numeric_limits<double>::infinity();
  if (path.size() == 1) {
    ArmMeshDistance d = distance(path[0], caps, object);
    c.queries = 1;
    if (checks.self_collision && !d.collision) {
      const SelfDistance s = self_distance(path[0], caps);
      if (s.collision) d.collision = c.self = true;
      d.distance = std::min(d.distance, 0.5 * s.distance);  // as check_motion counts it
    }
    if (d.collision) {
      c.colliding_edges = 1;
      c.first_colliding_edge = 0;
      c.witness_tau = 0;
    }
    bound = d.distance;
  }
  MotionCheckOptions options;
  options.self_collision = checks.self_collision;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const MotionCheckResult r = check_motion(path[k], path[k + 1], caps, object, options);
    c.queries += r.queries;
    c.exhausted = c.exhausted || r.exhausted;
    if (r.collision) {
      if (c.first_colliding_edge < 0) {
        c.first_colliding_edge = static_cast<long>(k);
        c.witness_tau = r.witness_tau;
        c.self = r.self;
      }
      ++c.colliding_edges;
    } else {
      bound = std::min(bound, r.clearance_bound);
    }
  }
  c.correct = c.colliding_edges == 0;
  c.clearance_bound = c.correct ? bound : 0;
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

}  // namespace cdecom::planning
