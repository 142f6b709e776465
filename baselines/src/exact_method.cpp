// The exact method: CD-ECoM done exactly (core/query/arm_mesh.h), with the object BVH.
#include "exact_method.h"

#include <cmath>

#include "cdecom/query/self_collision.h"

namespace cdecom {

ExactMethod::ExactMethod(CapModel caps, Traversal traversal) : caps_(caps) { options_.traversal = traversal; }

std::string ExactMethod::name() const {
  return options_.traversal == Traversal::bvh ? "exact" : "exact-nobvh";
}

void ExactMethod::prepare(const TriangleMesh& object) { object_ = prepare_object(object); }

void ExactMethod::set_configuration(const Arm& arm) {
  validate_arm(arm, caps_);  // bad input fails here, as before, not at the first query
  configuration_ = arm;
  arm_ready_ = false;
}

// Before any configuration: the empty arm, as callers probing self_collide() for support expect.
const PreparedArm& ExactMethod::prepared() const {
  if (!arm_ready_ && !configuration_.sections.empty()) cdecom::prepare_arm(configuration_, caps_, arm_);
  arm_ready_ = true;
  return arm_;
}

bool ExactMethod::collide() { return cdecom::collide(configuration_, caps_, object_, options_); }

std::optional<double> ExactMethod::distance() { return cdecom::distance(prepared(), object_, options_).distance; }

// distance() reports collision exactly when collide() does (same per-pair tests and ε rule, §4.3;
// tests/core/test_arm_mesh and tests/baselines/test_collide_and_distance check it).
Method::Answer ExactMethod::collide_and_distance() {
  const ArmMeshDistance d = cdecom::distance(prepared(), object_, options_);
  Answer a;
  a.collision = d.collision;
  a.distance = d.distance;
  return a;
}

std::optional<bool> ExactMethod::self_collide() { return cdecom::self_collide(prepared()); }

std::optional<double> ExactMethod::self_distance() { return cdecom::self_distance(prepared()).distance; }

std::size_t ExactMethod::model_bytes() const { return prepared().bytes(); }

std::size_t ExactMethod::object_bytes() const { return object_.bytes(); }

}  // namespace cdecom
