// fcl-capsules:K (see fcl_capsules_method.h).
#include "fcl_capsules_method.h"
#include "method_factories.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "fcl_bvh.h"

namespace cdecom {

namespace {

class FclCapsulesMethod final : public Method {
 public:
  FclCapsulesMethod(int capsules_per_section, CapModel caps) : k_(capsules_per_section), caps_(caps) {}

  std::string name() const override { return "fcl-capsules:" + std::to_string(k_); }

  void prepare(const TriangleMesh& object) override { object_ = make_fcl_bvh(object); }

  void set_configuration(const Arm& arm) override {
    capsules_.clear();  // an invalid arm (InputError) must not leave the last configuration's answers
    poses_.clear();
    validate_arm(arm, caps_);  // the same question as every method: flat caps keep |κ|w < 1
    const ArmFrames frames = forward_kinematics(arm);
    capsules_.reserve(arm.sections.size() * static_cast<std::size_t>(k_));
    poses_.reserve(capsules_.capacity());
    for (std::size_t i = 0; i < arm.sections.size(); ++i) {
      const Section& sec = arm.sections[i];
      const Frame& F = frames.start[i];
      const double l = sec.s / k_;
      Vec3 a = F.translation();
      for (int j = 0; j < k_; ++j) {
        const Vec3 b = backbone_point(F, sec.kappa, (j + 1) * l);
        // The tangent at mid-arc is parallel to the chord: that frame's z is the capsule axis.
        fcl::Transform3<double> pose = F * arc_transform(sec.kappa, (j + 0.5) * l);
        pose.translation() = 0.5 * (a + b);
        capsules_.emplace_back(sec.w, (b - a).norm());
        poses_.push_back(pose);
        a = b;
      }
    }
  }

  // Capsule against triangles: surfaces only, so a capsule wholly inside a closed object is missed.
  bool collide() override {
    if (!object_) return false;
    const fcl::CollisionRequest<double> request;  // one contact: stop at the first hit
    for (std::size_t c = 0; c < capsules_.size(); ++c) {
      fcl::CollisionResult<double> result;
      fcl::collide(&capsules_[c], poses_[c], object_.get(), kIdentity, request, result);
      if (result.isCollision()) return true;
    }
    return false;
  }

  std::optional<double> distance() override {
    if (!object_ || capsules_.empty()) return std::numeric_limits<double>::infinity();
    // FCL's defaults, as users run it: libccd's GJK, stopping once a step gains < 1e-6 m, so a
    // distance can come out up to about that much too large.
    const fcl::DistanceRequest<double> request;
    // One result across the capsules: FCL prunes each traversal against the best so far.
    fcl::DistanceResult<double> result;
    for (std::size_t c = 0; c < capsules_.size(); ++c)
      fcl::distance(&capsules_[c], poses_[c], object_.get(), kIdentity, request, result);
    // A penetrating capsule gives FCL's −1 ("in collision"): a separation never goes below 0.
    return std::max(0.0, result.min_distance);
  }

  std::size_t model_bytes() const override {
    return capsules_.size() * (sizeof(fcl::Capsule<double>) + sizeof(fcl::Transform3<double>));
  }
  std::size_t object_bytes() const override { return fcl_bvh_bytes(object_.get()); }

 private:
  static inline const fcl::Transform3<double> kIdentity = fcl::Transform3<double>::Identity();
  int k_;
  CapModel caps_;
  std::shared_ptr<FclBvh> object_;
  std::vector<fcl::Capsule<double>> capsules_;  // centred, along local z (FCL's convention)
  std::vector<fcl::Transform3<double>> poses_;
};

}  // namespace

std::unique_ptr<Method> make_fcl_capsules_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "fcl-capsules") return nullptr;
  require_resolution(spec, 1, "capsules", 16);
  choose_options(spec, {});
  return std::make_unique<FclCapsulesMethod>(spec.resolution, caps);
}

}  // namespace cdecom
