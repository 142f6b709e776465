// The exact method: CD-ECoM done exactly (core/query/arm_mesh.h), with the object BVH.
#include "exact_method.h"

#include <cmath>

namespace cdecom {

ExactMethod::ExactMethod(CapModel caps, Traversal traversal) : caps_(caps) { options_.traversal = traversal; }

std::string ExactMethod::name() const {
  return options_.traversal == Traversal::bvh ? "exact" : "exact-nobvh";
}

void ExactMethod::prepare(const TriangleMesh& object) { object_ = prepare_object(object); }

void ExactMethod::set_configuration(const Arm& arm) { cdecom::prepare_arm(arm, caps_, arm_); }

bool ExactMethod::collide() { return cdecom::collide(arm_, object_, options_); }

std::optional<double> ExactMethod::distance() { return cdecom::distance(arm_, object_, options_).distance; }

std::size_t ExactMethod::model_bytes() const { return arm_.bytes(); }

std::size_t ExactMethod::object_bytes() const { return object_.bytes(); }

}  // namespace cdecom
