// fcl-octree:R[:K] (see fcl_octree_method.h).
#include "fcl_octree_method.h"
#include "method_factories.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include <fcl/geometry/octree/octree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <octomap/OcTree.h>

#include "cdecom/bvh/object_bvh.h"
#include "cdecom/error.h"
#include "cdecom/mesh/topology.h"
#include "cdecom/query/point_in_mesh.h"
#include "fcl_capsule_chain.h"

namespace cdecom {

namespace {

// Triangle against the box centre c, half edge h: the 13 separating axes of Akenine-Möller's test
// (the box's 3 axes, the triangle's normal, the 9 edge cross products). Touching counts as meeting,
// and the box is grown by 1e-9 of the coordinates' size: a face lying exactly on a voxel boundary
// (a wall at x = 0.30 with 1 cm voxels) must not be lost to rounding by the voxels on both sides,
// so the voxel set stays conservative.
bool triangle_meets_box(const Vec3& c, double h0, const Vec3& a0, const Vec3& b0, const Vec3& c0) {
  const double h = h0 + 1e-9 * (h0 + c.cwiseAbs().maxCoeff());
  const Vec3 v[3] = {a0 - c, b0 - c, c0 - c};
  const Vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  auto separated = [&](const Vec3& axis) {
    const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
    const double r = h * (std::abs(axis.x()) + std::abs(axis.y()) + std::abs(axis.z()));
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  for (int k = 0; k < 3; ++k) {
    Vec3 axis = Vec3::Zero();
    axis[k] = 1;
    if (separated(axis)) return false;
  }
  if (separated(e[0].cross(e[1]))) return false;
  for (const Vec3& edge : e)
    for (int k = 0; k < 3; ++k) {
      Vec3 unit = Vec3::Zero();
      unit[k] = 1;
      if (separated(unit.cross(edge))) return false;
    }
  return true;
}

// The occupancy octree of a mesh (see the header), built top-down: a cube no triangle meets is
// wholly inside or wholly outside (it is connected and the surface does not cross it), so its
// centre decides it and it becomes one coarse leaf, as octomap's prune() would make it; cubes a
// triangle meets are split down to voxels. Cost ∝ surface voxels, not volume.
class VoxelTree : public octomap::OcTree {
 public:
  VoxelTree(const TriangleMesh& mesh, double res) : octomap::OcTree(res), mesh_(&mesh) {
    if (mesh.triangles.empty()) return;
    lo_ = hi_ = mesh.vertices[mesh.triangles[0][0]];
    for (const auto& t : mesh.triangles)
      for (int v : t) lo_ = lo_.cwiseMin(mesh.vertices[v]), hi_ = hi_.cwiseMax(mesh.vertices[v]);
    const double range = 32767 * res;  // keys are 16 bits around the origin
    if (lo_.minCoeff() <= -range || hi_.maxCoeff() >= range)
      throw InputError("fcl-octree: the object reaches outside the octree's range (±" + std::to_string(range) +
                       " m at a voxel of " + std::to_string(res) + " m)");
    if (analyze_topology(mesh).closed()) inside_ = std::make_unique<ObjectBVH>(mesh);
    std::vector<int> all(mesh.triangles.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    root = new octomap::OcTreeNode();  // as octomap's own updateNode starts a tree
    tree_size = 1;
    fill_children(root, 0, {0, 0, 0}, all);
    updateInnerOccupancy();  // inner nodes hold their children's maximum, as FCL's traversal expects
    mesh_ = nullptr;         // only the voxels are kept
    inside_.reset();
  }

 private:
  void fill_children(octomap::OcTreeNode* node, int depth, const std::array<int, 3>& base, const std::vector<int>& tris) {
    const int half = 1 << (15 - depth);  // keys per child edge (octomap's child index bits)
    const double edge = half * resolution;
    const float occupied = getClampingThresMaxLog();
    for (unsigned i = 0; i < 8; ++i) {
      const std::array<int, 3> b = {base[0] + ((i & 1) ? half : 0), base[1] + ((i & 2) ? half : 0),
                                    base[2] + ((i & 4) ? half : 0)};
      const Vec3 lo((b[0] - 32768) * resolution, (b[1] - 32768) * resolution, (b[2] - 32768) * resolution);
      if ((lo.array() > hi_.array()).any() || ((lo.array() + edge) < lo_.array()).any()) continue;  // off the object
      const Vec3 centre = lo + Vec3::Constant(0.5 * edge);
      std::vector<int> meeting;
      for (int t : tris) {
        const auto& f = mesh_->triangles[t];
        if (triangle_meets_box(centre, 0.5 * edge, mesh_->vertices[f[0]], mesh_->vertices[f[1]], mesh_->vertices[f[2]]))
          meeting.push_back(t);
      }
      if (meeting.empty() && !(inside_ && point_in_closed_mesh(centre, *inside_))) continue;  // empty cube
      octomap::OcTreeNode* child = createNodeChild(node, i);
      if (meeting.empty() || depth + 1 == 16)
        child->setLogOdds(occupied);  // a solid cube, or a voxel the surface meets
      else
        fill_children(child, depth + 1, b, meeting);
    }
  }

  const TriangleMesh* mesh_;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  std::unique_ptr<ObjectBVH> inside_;  // for a closed mesh: containment decides untouched cubes
};

class FclOctreeMethod final : public Method {
 public:
  FclOctreeMethod(int voxel_mm, int capsules_per_section, CapModel caps)
      : voxel_mm_(voxel_mm), k_(capsules_per_section), caps_(caps) {}

  std::string name() const override { return "fcl-octree:" + std::to_string(voxel_mm_) + ":" + std::to_string(k_); }

  void prepare(const TriangleMesh& object) override {
    octree_.reset();
    map_ = std::make_shared<VoxelTree>(object, voxel_mm_ * 1e-3);
    if (map_->getRoot() && map_->nodeHasChildren(map_->getRoot())) octree_ = std::make_shared<fcl::OcTree<double>>(map_);
  }

  void set_configuration(const Arm& arm) override { chain_.set(arm, k_, caps_); }

  // Voxels are solid boxes, so a closed object's interior counts (its voxels are occupied).
  bool collide() override { return octree_ && chain_.collides(octree_.get()); }

  std::optional<double> distance() override {
    return octree_ ? chain_.distance(octree_.get()) : std::numeric_limits<double>::infinity();
  }

  std::optional<bool> self_collide() override { return chain_.self_collides(); }
  std::optional<double> self_distance() override { return chain_.self_distance(); }

  std::size_t model_bytes() const override { return chain_.bytes(); }
  std::size_t object_bytes() const override { return map_ ? map_->memoryUsage() + sizeof(fcl::OcTree<double>) : 0; }

 private:
  int voxel_mm_, k_;
  CapModel caps_;
  std::shared_ptr<VoxelTree> map_;
  std::shared_ptr<fcl::OcTree<double>> octree_;
  FclCapsuleChain chain_;
};

}  // namespace

std::unique_ptr<Method> make_fcl_octree_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "fcl-octree") return nullptr;
  if (!spec.has_resolution)
    throw InputError("--method 'fcl-octree': give the voxel edge in millimetres after a colon, e.g. fcl-octree:10 "
                     "(or fcl-octree:10:16 for 16 capsules per section)");
  int k = 16;
  if (spec.options.size() > 1)
    throw InputError("--method '" + spec.text + "': fcl-octree:R takes one option, K (capsules per section)");
  if (!spec.options.empty()) {
    const std::string& text = spec.options[0];
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE || v < 1 || v > 100'000)
      throw InputError("--method '" + spec.text + "': K (capsules per section, after R) must be a positive integer");
    k = static_cast<int>(v);
  }
  return std::make_unique<FclOctreeMethod>(spec.resolution, k, caps);
}

}  // namespace cdecom
