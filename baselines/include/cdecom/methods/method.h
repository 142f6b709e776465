#pragma once
// The one seam every collision method sits behind (architecture.md "The method interface"): the
// harness, the CLI and the tests use exact, paper and every baseline the same way.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

class Method {
 public:
  virtual ~Method() = default;
  // The method's name as given to --method, with its resolution (e.g. "fcl-mesh:2000").
  virtual std::string name() const = 0;
  // Once per object: the mesh in world coordinates (pose applied), with whether it is closed.
  virtual void prepare(const TriangleMesh& object) = 0;
  // Once per arm, before its first configuration: what a method may fix for every configuration
  // of this arm. The tessellated methods fix their mesh topology from the sections' length ranges
  // (arm_tessellation.h); without this call they fix it from the first configuration they see.
  virtual void prepare_arm(const ArmDescription& /*arm*/) {}
  // Once per arm configuration: kinematics for exact methods; tessellation + build for meshes.
  virtual void set_configuration(const Arm& arm) = 0;
  virtual bool collide() = 0;
  // Separation (0 when colliding) where the method has one.
  virtual std::optional<double> distance() = 0;
  // Both answers for the current configuration, as collide() and distance() give them; a method
  // whose distance already decides the collision answers with one query (exact: `cdecom check`
  // runs the search once instead of collide then distance).
  struct Answer {
    bool collision = false;
    std::optional<double> distance;
  };
  virtual Answer collide_and_distance() {
    Answer a;
    a.collision = collide();
    a.distance = distance();
    return a;
  }
  // Self-collision of the current configuration in the method's own model of the arm, under the
  // rule of core query/self_collision.h (self_counted_parts); nullopt where the method has no self
  // version. exact: the exact self query; fcl-capsules and fcl-octree: the capsule chain's counted
  // pairs; fcl-mesh: per-section FCL models of the tessellation's counted triangles.
  virtual std::optional<bool> self_collide() { return std::nullopt; }
  virtual std::optional<double> self_distance() { return std::nullopt; }  // 0 when colliding
  virtual std::size_t model_bytes() const = 0;   // what it stores of the arm configuration
  virtual std::size_t object_bytes() const = 0;  // what it stores of the object
};

// Makes a method from its --method name ("exact", "paper", "fcl-mesh:8000:aabb:refit", ...).
// Throws InputError for an unknown name, an invalid resolution or option, listing the known methods.
std::unique_ptr<Method> make_method(const std::string& spec, CapModel caps);

}  // namespace cdecom
