#include "method_factories.h"

#include "cdecom/error.h"
#include "fcl_capsules_method.h"
#include "fcl_mesh_method.h"
#include "bullet_gimpact_method.h"
#include "ode_opcode_method.h"
#include "cgal_points_method.h"

namespace cdecom {

// Baseline families add their factory here (one line each) as they land.
std::vector<MethodFactory> method_factories() { return {make_fcl_mesh_method, make_fcl_capsules_method, make_bullet_gimpact_method, make_ode_opcode_method, make_cgal_points_method}; }

std::vector<std::string> baseline_method_names() { return {"fcl-mesh:N", "fcl-capsules:K", "bullet-gimpact:N", "ode-opcode:N", "cgal-points:N"}; }

void require_resolution(const std::string& name, int n, bool has_resolution, int minimum, const std::string& unit,
                        int example) {
  if (!has_resolution)
    throw InputError("--method '" + name + "': give the " + unit + " per section after a colon, e.g. " + name + ":" +
                     std::to_string(example));
  if (n < minimum)
    throw InputError("--method '" + name + ":" + std::to_string(n) + "': needs at least " + std::to_string(minimum) +
                     " " + unit + " per section");
}

}  // namespace cdecom
