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
  bool collide() override { return object_ && chain_.collides(object_.get()); }

  std::optional<double> distance() override {
    return object_ ? chain_.distance(object_.get()) : std::numeric_limits<double>::infinity();
  }

  std::optional<bool> self_collide() override { return chain_.self_collides(); }
  std::optional<double> self_distance() override { return chain_.self_distance(); }

  std::size_t model_bytes() const override { return chain_.bytes(); }
  std::size_t object_bytes() const override { return fcl_bvh_bytes(object_.get()); }

 private:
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
