#pragma once
// fcl-mesh:N[:obbrss|aabb|rss|kios][:rebuild|refit] — the arm tessellated at N triangles per
// section (a fixed topology per arm, arm_tessellation.h) as an FCL 0.7 BVHModel<BV>, against the
// object's BVHModel<BV> built once. BV: OBBRSS (the default, FCL's choice for distance), AABB,
// RSS or kIOS. rebuild (the paper's protocol): a new model per configuration; refit: the vertices
// replaced and every node refit top-down (fcl_bvh.h: FCL's bottom-up refit is wrong).
//
// Mesh–mesh queries see surfaces only: an arm wholly inside a closed object (or an object wholly
// inside the arm) is reported as not colliding, with the distance between the two surfaces.
// The tessellation is inscribed, so the arm is slightly thin: distances come out too large and
// shallow contacts are missed; the error shrinks like 1/N (baselines/README.md).
#include <memory>
#include <string>

#include "cdecom/methods/method.h"

namespace cdecom {

struct MethodSpec;  // method_factories.h

// MethodFactory for "fcl-mesh:N[:BV][:rebuild|refit]" (N ≥ 24). InputError for "fcl-mesh" without
// N, N < 24 or an unknown option.
std::unique_ptr<Method> make_fcl_mesh_method(const MethodSpec& spec, CapModel caps);

}  // namespace cdecom
