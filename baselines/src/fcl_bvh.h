#pragma once
// Shared by the two FCL baselines: a cdecom mesh as FCL's BVHModel<BV>, its top-down refit, and
// what such a model stores. OBBRSS is the BV FCL's own examples use for mesh distance (FclBvh);
// fcl-mesh also offers AABB, RSS and kIOS. FCL headers stay private to the FCL method files.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/AABB.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/math/bv/RSS.h>
#include <fcl/math/bv/kIOS.h>

#include "cdecom/error.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

template <typename BV>
using FclModel = fcl::BVHModel<BV>;
using FclBvh = FclModel<fcl::OBBRSS<double>>;

// A new model built from scratch (beginModel/addSubModel/endModel, top-down split). nullptr for a
// mesh without triangles (FCL cannot build an empty model).
// The triangles as FCL's, for make_fcl_model (a subset of a mesh's triangles may be given).
inline std::vector<fcl::Triangle> fcl_triangles(const std::vector<std::array<int, 3>>& in) {
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(in.size());
  for (const auto& t : in)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  return triangles;
}

template <typename BV>
std::shared_ptr<FclModel<BV>> make_fcl_model(const std::vector<Vec3>& vertices, const std::vector<fcl::Triangle>& triangles) {
  if (triangles.empty()) return nullptr;
  auto model = std::make_shared<FclModel<BV>>();
  // cdecom's Vec3 is FCL's Vector3<double> (both Eigen::Vector3d): the vertices go in unconverted.
  int status = model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  if (status == fcl::BVH_OK) status = model->addSubModel(vertices, triangles);
  if (status == fcl::BVH_OK) status = model->endModel();
  if (status != fcl::BVH_OK)
    throw InputError("FCL could not build a BVH of " + std::to_string(triangles.size()) +
                     " triangles (BVH status " + std::to_string(status) + ")");
  return model;
}

template <typename BV>
std::shared_ptr<FclModel<BV>> make_fcl_model(const TriangleMesh& mesh) {
  return make_fcl_model<BV>(mesh.vertices, fcl_triangles(mesh.triangles));
}

inline std::shared_ptr<FclBvh> make_fcl_bvh(const TriangleMesh& mesh) { return make_fcl_model<fcl::OBBRSS<double>>(mesh); }

// The model's vertices replaced (same count and order, same triangles) and every node's BV fitted
// again top-down from the primitives under it, keeping the tree. Never bottom-up: FCL 0.7's
// bottom-up refit (endUpdateModel's default) merges child BVs into bounds that give wrong
// distances. FCL fits each node over the new and the previous vertices (a swept volume, for its
// continuous collision); the previous ones are set equal to the new first, so the BVs are those of
// this configuration only.
template <typename BV>
void refit_fcl_model_top_down(FclModel<BV>& model, const std::vector<Vec3>& vertices) {
  int status = model.beginUpdateModel();
  if (status == fcl::BVH_OK) status = model.updateSubModel(vertices);
  if (status == fcl::BVH_OK) {
    std::copy(model.vertices, model.vertices + model.num_vertices, model.prev_vertices);
    status = model.endUpdateModel(/*refit=*/true, /*bottomup=*/false);
  }
  if (status != fcl::BVH_OK) throw std::logic_error("FCL refit failed (BVH status " + std::to_string(status) + ")");
}

// Vertices + triangles + BVH nodes + the primitive index array FCL allocates with them (and the
// previous-vertex array an updated model keeps). BVHModel::memUsage only prints.
template <typename BV>
std::size_t fcl_model_bytes(const FclModel<BV>* model) {
  if (!model) return 0;
  const auto tris = static_cast<std::size_t>(model->num_tris), verts = static_cast<std::size_t>(model->num_vertices);
  return verts * sizeof(fcl::Vector3<double>) * (model->prev_vertices ? 2 : 1) +
         tris * (sizeof(fcl::Triangle) + sizeof(unsigned int)) +
         static_cast<std::size_t>(model->getNumBVs()) * sizeof(fcl::BVNode<BV>);
}

inline std::size_t fcl_bvh_bytes(const FclBvh* model) { return fcl_model_bytes(model); }

}  // namespace cdecom
