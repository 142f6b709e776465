#pragma once
// fcl-mesh:N — the arm tessellated at N triangles per section (arm_tessellation.h) as an FCL 0.7
// BVHModel<OBBRSS>, rebuilt for every configuration, against the object's BVHModel built once.
//
// Mesh–mesh queries see surfaces only: an arm wholly inside a closed object (or an object wholly
// inside the arm) is reported as not colliding, with the distance between the two surfaces.
// The tessellation is inscribed, so the arm is slightly thin: distances come out too large and
// shallow contacts are missed; the error shrinks like 1/N (baselines/README.md).
#include <memory>
#include <string>

#include "cdecom/methods/method.h"

namespace cdecom {

// MethodFactory for "fcl-mesh:N" (N ≥ 24). InputError for "fcl-mesh" without N or N < 24.
std::unique_ptr<Method> make_fcl_mesh_method(const std::string& name, int n, bool has_resolution, CapModel caps);

}  // namespace cdecom
