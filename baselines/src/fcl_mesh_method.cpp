// fcl-mesh:N[:BV][:rebuild|refit] (see fcl_mesh_method.h).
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

template <typename BV>
class FclMeshMethod final : public Method {
 public:
  FclMeshMethod(int triangles_per_section, CapModel caps, HierarchyUpdate update, std::string bv_name)
      : n_(triangles_per_section), caps_(caps), update_(update), bv_name_(std::move(bv_name)),
        tessellation_(caps, triangles_per_section) {}

  std::string name() const override {
    return "fcl-mesh:" + std::to_string(n_) + (bv_name_ == "obbrss" ? "" : ":" + bv_name_) +
           (update_ == HierarchyUpdate::refit ? ":refit" : "");
  }

  void prepare(const TriangleMesh& object) override { object_ = make_fcl_model<BV>(object); }
  void prepare_arm(const ArmDescription& arm) override { tessellation_.set_description(arm); }

  // rebuild: a new tessellation and a new model; refit: the same model's vertices moved and its
  // nodes refit top-down. Both are part of the timed cost.
  void set_configuration(const Arm& arm) override {
    if (update_ == HierarchyUpdate::refit && arm_) {
      tessellation_.move(arm, vertices_, [this] { arm_.reset(); });
      refit_fcl_model_top_down(*arm_, vertices_);
      return;
    }
    arm_.reset();
    const TriangleMesh mesh = tessellation_.tessellate(arm);
    arm_ = make_fcl_model<BV>(mesh);
    if (update_ == HierarchyUpdate::refit) vertices_ = mesh.vertices;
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

  std::size_t model_bytes() const override { return fcl_model_bytes(arm_.get()); }
  std::size_t object_bytes() const override { return fcl_model_bytes(object_.get()); }

 private:
  static inline const fcl::Transform3<double> kIdentity = fcl::Transform3<double>::Identity();
  int n_;
  CapModel caps_;
  HierarchyUpdate update_;
  std::string bv_name_;
  TessellatedArm tessellation_;
  std::vector<Vec3> vertices_;  // refit: the arm's vertices, moved in place
  std::shared_ptr<FclModel<BV>> object_, arm_;  // both in world coordinates
};

template <typename BV>
std::unique_ptr<Method> make(int n, CapModel caps, HierarchyUpdate update, const std::string& bv) {
  return std::make_unique<FclMeshMethod<BV>>(n, caps, update, bv);
}

}  // namespace

std::unique_ptr<Method> make_fcl_mesh_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "fcl-mesh") return nullptr;
  require_resolution(spec, kMinTriangles, "triangles", 2000);
  const std::vector<std::string> o = choose_options(spec, {{"obbrss", "aabb", "rss", "kios"}, {"rebuild", "refit"}});
  const HierarchyUpdate update = o[1] == "refit" ? HierarchyUpdate::refit : HierarchyUpdate::rebuild;
  const int n = spec.resolution;
  if (o[0] == "aabb") return make<fcl::AABB<double>>(n, caps, update, o[0]);
  if (o[0] == "rss") return make<fcl::RSS<double>>(n, caps, update, o[0]);
  if (o[0] == "kios") return make<fcl::kIOS<double>>(n, caps, update, o[0]);
  return make<fcl::OBBRSS<double>>(n, caps, update, o[0]);
}

}  // namespace cdecom
