#pragma once
// Shared by the two FCL baselines: a cdecom mesh as FCL's BVHModel<OBBRSS> (the BV FCL's own
// examples use for mesh distance), and what such a model stores. FCL headers stay private to the
// FCL method files.
#include <cstddef>
#include <memory>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

using FclBvh = fcl::BVHModel<fcl::OBBRSS<double>>;

// A new model built from scratch (beginModel/addSubModel/endModel, top-down split). Never refit:
// FCL 0.7's bottom-up refit (endUpdateModel's default) leaves bounds that give wrong distances.
// nullptr for a mesh without triangles (FCL cannot build an empty model).
std::shared_ptr<FclBvh> make_fcl_bvh(const TriangleMesh& mesh);

// Vertices + triangles + BVH nodes + the primitive index array FCL allocates with them.
// (BVHModel::memUsage only prints; it returns a status code.)
std::size_t fcl_bvh_bytes(const FclBvh* model);

}  // namespace cdecom
