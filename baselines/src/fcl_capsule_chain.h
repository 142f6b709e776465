#pragma once
// The arm as FCL capsules on each section's chord polyline, shared by fcl-capsules:K and
// fcl-octree:R:K (their accuracy bounds: fcl_capsules_method.h), with the chain's self-collision.
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "cdecom/arm.h"
#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/query/self_collision.h"

namespace cdecom {

struct FclCapsuleChain {
  static inline const fcl::Transform3<double> kIdentity = fcl::Transform3<double>::Identity();
  std::vector<fcl::Capsule<double>> capsules;  // centred, along local z (FCL's convention)
  std::vector<fcl::Transform3<double>> poses;
  std::vector<Section> sections;  // of the configuration, for the self rule
  int per_section = 0;            // capsule c covers arc length [j l, (j+1) l] of section c / K, j = c % K
  CapModel caps = CapModel::flat;

  // K capsules of radius w per section, between K + 1 backbone points at equal arc length.
  // Validated first: an invalid arm (InputError) leaves the chain empty, never the last one.
  void set(const Arm& arm, int k, CapModel cap_model) {
    capsules.clear();
    poses.clear();
    sections.clear();
    validate_arm(arm, cap_model);  // the same question as every method: flat caps keep |κ|w < 1
    sections = arm.sections, per_section = k, caps = cap_model;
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

  // The capsule pairs the self rule counts (self_counted_parts), each once: for each section pair
  // and counted part, the capsules whose arc-length spans overlap it. A capsule straddling the edge
  // of the exempt neighbourhood counts whole, so the chain errs towards false alarms there, as its
  // chords do elsewhere.
  std::vector<std::pair<std::size_t, std::size_t>> self_pairs() const {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    const std::size_t k = static_cast<std::size_t>(per_section);
    for (std::size_t i = 0; i < sections.size(); ++i)
      for (std::size_t j = i + 1; j < sections.size(); ++j) {
        const SelfCountedParts parts = self_counted_parts(sections[i], sections[j], j == i + 1, caps);
        const double li = sections[i].s / per_section, lj = sections[j].s / per_section;
        for (int p = 0; p < parts.n; ++p)
          for (std::size_t a = 0; a < k; ++a) {
            if (!(a * li < parts.a[p].hi && (a + 1) * li > parts.a[p].lo)) continue;
            for (std::size_t b = 0; b < k; ++b)
              if (b * lj < parts.b[p].hi && (b + 1) * lj > parts.b[p].lo) out.emplace_back(i * k + a, j * k + b);
          }
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // A capsule's bounding sphere: its centre, half its length plus its radius. Pairs whose spheres
  // are apart skip FCL's narrowphase (the cull a broadphase manager would make).
  double reach(std::size_t c) const { return capsules[c].lz / 2 + capsules[c].radius; }
  double sphere_gap(std::size_t a, std::size_t b) const {
    return (poses[a].translation() - poses[b].translation()).norm() - reach(a) - reach(b);
  }

  bool self_collides() const {
    const fcl::CollisionRequest<double> request;
    for (const auto& [a, b] : self_pairs()) {
      if (sphere_gap(a, b) > 0) continue;
      fcl::CollisionResult<double> result;
      fcl::collide(&capsules[a], poses[a], &capsules[b], poses[b], request, result);
      if (result.isCollision()) return true;
    }
    return false;
  }

  // The least separation over the counted pairs, FCL's capsule–capsule distance (+inf: none).
  double self_distance() const {
    double best = std::numeric_limits<double>::infinity();
    const fcl::DistanceRequest<double> request;
    for (const auto& [a, b] : self_pairs()) {
      if (sphere_gap(a, b) >= best) continue;
      fcl::DistanceResult<double> result;
      fcl::distance(&capsules[a], poses[a], &capsules[b], poses[b], request, result);
      best = std::min(best, std::max(0.0, result.min_distance));
    }
    return best;
  }

  std::size_t bytes() const { return capsules.size() * (sizeof(fcl::Capsule<double>) + sizeof(fcl::Transform3<double>)); }
};

}  // namespace cdecom
