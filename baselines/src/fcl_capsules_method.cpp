// fcl-capsules:K (see fcl_capsules_method.h).
#include "fcl_capsules_method.h"
#include "method_factories.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "cdecom/error.h"
#include "fcl_bvh.h"
#include "fcl_capsule_chain.h"

namespace cdecom {

namespace {

class FclCapsulesMethod final : public Method {
 public:
  FclCapsulesMethod(int capsules_per_section, CapModel caps) : k_(capsules_per_section), caps_(caps) {}

  std::string name() const override { return "fcl-capsules:" + std::to_string(k_); }

  void prepare(const TriangleMesh& object) override { object_ = make_fcl_bvh(object); }

  void set_configuration(const Arm& arm) override { chain_.set(arm, k_, caps_); }

  // Capsule against triangles: surfaces only, so a capsule wholly inside a closed object is missed.
  bool collide() override {
    if (!object_) return false;
    const fcl::CollisionRequest<double> request;  // one contact: stop at the first hit
    for (std::size_t c = 0; c < chain_.capsules.size(); ++c) {
      fcl::CollisionResult<double> result;
      fcl::collide(&chain_.capsules[c], chain_.poses[c], object_.get(), kIdentity, request, result);
      if (result.isCollision()) return true;
    }
    return false;
  }

  std::optional<double> distance() override {
    if (!object_ || chain_.capsules.empty()) return std::numeric_limits<double>::infinity();
    // FCL's defaults, as users run it: libccd's GJK, stopping once a step gains < 1e-6 m, so a
    // distance can come out up to about that much too large.
    const fcl::DistanceRequest<double> request;
    // One result across the capsules: FCL prunes each traversal against the best so far.
    fcl::DistanceResult<double> result;
    for (std::size_t c = 0; c < chain_.capsules.size(); ++c)
      fcl::distance(&chain_.capsules[c], chain_.poses[c], object_.get(), kIdentity, request, result);
    // A penetrating capsule gives FCL's −1 ("in collision"): a separation never goes below 0.
    return std::max(0.0, result.min_distance);
  }

  std::size_t model_bytes() const override { return chain_.bytes(); }
  std::size_t object_bytes() const override { return fcl_bvh_bytes(object_.get()); }

 private:
  static inline const fcl::Transform3<double> kIdentity = fcl::Transform3<double>::Identity();
  int k_;
  CapModel caps_;
  std::shared_ptr<FclBvh> object_;
  FclCapsuleChain chain_;
};

}  // namespace

std::unique_ptr<Method> make_fcl_capsules_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "fcl-capsules") return nullptr;
  require_resolution(spec, 1, "capsules", 16);
  choose_options(spec, {});
  return std::make_unique<FclCapsulesMethod>(spec.resolution, caps);
}

}  // namespace cdecom
