#include "fcl_bvh.h"

#include <string>
#include <vector>

#include "cdecom/error.h"

namespace cdecom {

std::shared_ptr<FclBvh> make_fcl_bvh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return nullptr;
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  auto model = std::make_shared<FclBvh>();
  // cdecom's Vec3 is FCL's Vector3<double> (both Eigen::Vector3d): the vertices go in unconverted.
  int status = model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh.vertices.size()));
  if (status == fcl::BVH_OK) status = model->addSubModel(mesh.vertices, triangles);
  if (status == fcl::BVH_OK) status = model->endModel();
  if (status != fcl::BVH_OK)
    throw InputError("FCL could not build a BVH of " + std::to_string(mesh.triangles.size()) +
                     " triangles (BVH status " + std::to_string(status) + ")");
  return model;
}

std::size_t fcl_bvh_bytes(const FclBvh* model) {
  if (!model) return 0;
  const auto tris = static_cast<std::size_t>(model->num_tris), verts = static_cast<std::size_t>(model->num_vertices);
  return verts * sizeof(fcl::Vector3<double>) + tris * (sizeof(fcl::Triangle) + sizeof(unsigned int)) +
         static_cast<std::size_t>(model->getNumBVs()) * sizeof(fcl::BVNode<fcl::OBBRSS<double>>);
}

}  // namespace cdecom
