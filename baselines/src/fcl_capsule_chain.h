#pragma once
// The arm as FCL capsules on each section's chord polyline, shared by fcl-capsules:K and
// fcl-octree:R:K (their accuracy bounds: fcl_capsules_method.h).
#include <algorithm>
#include <limits>
#include <vector>

#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "cdecom/arm.h"
#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom {

struct FclCapsuleChain {
  static inline const fcl::Transform3<double> kIdentity = fcl::Transform3<double>::Identity();
  std::vector<fcl::Capsule<double>> capsules;  // centred, along local z (FCL's convention)
  std::vector<fcl::Transform3<double>> poses;

  // K capsules of radius w per section, between K + 1 backbone points at equal arc length.
  // Validated first: an invalid arm (InputError) leaves the chain empty, never the last one.
  void set(const Arm& arm, int k, CapModel caps) {
    capsules.clear();
    poses.clear();
    validate_arm(arm, caps);  // the same question as every method: flat caps keep |κ|w < 1
    const ArmFrames frames = forward_kinematics(arm);
    capsules.reserve(arm.sections.size() * static_cast<std::size_t>(k));
    poses.reserve(capsules.capacity());
    for (std::size_t i = 0; i < arm.sections.size(); ++i) {
      const Section& sec = arm.sections[i];
      const Frame& F = frames.start[i];
      const double l = sec.s / k;
      Vec3 a = F.translation();
      for (int j = 0; j < k; ++j) {
        const Vec3 b = backbone_point(F, sec.kappa, (j + 1) * l);
        // The tangent at mid-arc is parallel to the chord: that frame's z is the capsule axis.
        fcl::Transform3<double> pose = F * arc_transform(sec.kappa, (j + 0.5) * l);
        pose.translation() = 0.5 * (a + b);
        capsules.emplace_back(sec.w, (b - a).norm());
        poses.push_back(pose);
        a = b;
      }
    }
  }

  // Whether a capsule touches `object` (placed at the identity), stopping at the first that does.
  bool collides(const fcl::CollisionGeometry<double>* object) const {
    const fcl::CollisionRequest<double> request;  // one contact: stop at the first hit
    for (std::size_t c = 0; c < capsules.size(); ++c) {
      fcl::CollisionResult<double> result;
      fcl::collide(&capsules[c], poses[c], object, kIdentity, request, result);
      if (result.isCollision()) return true;
    }
    return false;
  }

  // The least separation over the capsules, with FCL's defaults as users run it (libccd's GJK,
  // stopping once a step gains < 1e-6 m, so up to about that much too large). One result across
  // the capsules: FCL prunes each traversal against the best so far. FCL reports a penetrating
  // capsule as −1 ("in collision"): a separation never goes below 0.
  double distance(const fcl::CollisionGeometry<double>* object) const {
    if (capsules.empty()) return std::numeric_limits<double>::infinity();
    const fcl::DistanceRequest<double> request;
    fcl::DistanceResult<double> result;
    for (std::size_t c = 0; c < capsules.size(); ++c) fcl::distance(&capsules[c], poses[c], object, kIdentity, request, result);
    return std::max(0.0, result.min_distance);
  }

  std::size_t bytes() const { return capsules.size() * (sizeof(fcl::Capsule<double>) + sizeof(fcl::Transform3<double>)); }
};

}  // namespace cdecom
