#pragma once
// fcl-octree:R[:K] — the object as an OctoMap occupancy octree of voxel edge R millimetres, against
// the arm as FCL's capsule chain (K capsules per section, 16 when omitted; the chain of
// fcl-capsules:K). The representation continuum-robot planners use today: an occupancy map
// (MoveIt, Kuntz et al.'s interactive-rate tendon-robot planner) and capsules (design note
// motion-and-planning.md §5).
//
// The voxels are made conservatively from the mesh: every voxel whose box meets a triangle
// (separating-axis test), and, for a closed object, every voxel whose centre is inside it; so the
// occupied set covers the object and lies within √3·R of it. Against the capsule chain
// (fcl_capsules_method.h) that gives, with h the chain's largest sagitta:
//   d_round − h − √3·R ≤ d_octree ≤ d_round + h:
// voxels only add false collisions near the surface, the chain adds its own errors both ways.
#include <memory>

#include "cdecom/methods/method.h"

namespace cdecom {

struct MethodSpec;  // method_factories.h

// MethodFactory for "fcl-octree:R[:K]" (R ≥ 1 mm, K ≥ 1). InputError for a missing R or a bad K.
std::unique_ptr<Method> make_fcl_octree_method(const MethodSpec& spec, CapModel caps);

}  // namespace cdecom
