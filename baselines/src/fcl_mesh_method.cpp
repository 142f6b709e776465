// fcl-mesh:N (see fcl_mesh_method.h).
#include "fcl_mesh_method.h"
#include "method_factories.h"

#include <algorithm>
#include <limits>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "cdecom/error.h"
#include "cdecom/methods/arm_tessellation.h"
#include "fcl_bvh.h"

namespace cdecom {

namespace {

constexpr int kMinTriangles = 24;  // tessellation_layout's minimum for a tube

class FclMeshMethod final : public Method {
 public:
  FclMeshMethod(int triangles_per_section, CapModel caps) : n_(triangles_per_section), caps_(caps) {}

  std::string name() const override { return "fcl-mesh:" + std::to_string(n_); }

  void prepare(const TriangleMesh& object) override { object_ = make_fcl_bvh(object); }

  // A new model every time: the arm deforms, so nothing of the last build is valid (and FCL's
  // refit would give wrong distances). Tessellation and build are both part of the timed cost.
  void set_configuration(const Arm& arm) override {
    arm_.reset();  // an invalid arm (InputError) must not leave the last configuration's answers
    arm_ = make_fcl_bvh(tessellate_arm(arm, caps_, n_));
  }

  // Triangle against triangle: surfaces only, so an arm wholly inside a closed object is missed.
  bool collide() override {
    if (!arm_ || !object_) return false;
    const fcl::CollisionRequest<double> request;  // one contact: stop at the first hit
    fcl::CollisionResult<double> result;
    fcl::collide(arm_.get(), kIdentity, object_.get(), kIdentity, request, result);
    return result.isCollision();
  }

  std::optional<double> distance() override {
    if (!arm_ || !object_) return std::numeric_limits<double>::infinity();
    const fcl::DistanceRequest<double> request;
    fcl::DistanceResult<double> result;
    fcl::distance(arm_.get(), kIdentity, object_.get(), kIdentity, request, result);
    // Crossing surfaces give 0 (or FCL's −1 "in collision"): a separation never goes below 0.
    return std::max(0.0, result.min_distance);
  }

  std::size_t model_bytes() const override { return fcl_bvh_bytes(arm_.get()); }
  std::size_t object_bytes() const override { return fcl_bvh_bytes(object_.get()); }

 private:
  static inline const fcl::Transform3<double> kIdentity = fcl::Transform3<double>::Identity();
  int n_;
  CapModel caps_;
  std::shared_ptr<FclBvh> object_, arm_;  // both in world coordinates
};

}  // namespace

std::unique_ptr<Method> make_fcl_mesh_method(const std::string& name, int n, bool has_resolution, CapModel caps) {
  if (name != "fcl-mesh") return nullptr;
  require_resolution(name, n, has_resolution, kMinTriangles, "triangles", 2000);
  return std::make_unique<FclMeshMethod>(n, caps);
}

}  // namespace cdecom
