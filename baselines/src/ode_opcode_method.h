#pragma once
// ode-opcode:N[:rebuild|refit] — the paper's own baseline: Debian's ODE 0.16, whose trimesh
// collider is OPCODE. The arm tessellated with N triangles per section (a fixed topology per arm,
// arm_tessellation.h) as a dTriMesh against the object as a dTriMesh built once; dCollide asks for
// one contact. rebuild (the paper's protocol): new mesh data and OPCODE tree per configuration;
// refit: the vertices moved in place and the tree refit (dGeomTriMeshDataUpdate; OPCODE's
// no-leaf AABB tree refits bottom-up from the triangles, which is exact for boxes).
// Collision only: crossing surfaces, so an arm wholly inside a closed object is missed.
#include <memory>

#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/methods/method.h"

namespace cdecom {

struct MethodSpec;  // method_factories.h

class OdeOpcodeMethod final : public Method {
 public:
  OdeOpcodeMethod(int triangles_per_section, CapModel caps, HierarchyUpdate update = HierarchyUpdate::rebuild);
  ~OdeOpcodeMethod() override;
  std::string name() const override;
  void prepare(const TriangleMesh& object) override;
  void prepare_arm(const ArmDescription& arm) override { tessellation_.set_description(arm); }
  void set_configuration(const Arm& arm) override;
  bool collide() override;
  std::optional<double> distance() override { return std::nullopt; }
  std::size_t model_bytes() const override;
  std::size_t object_bytes() const override;

  // One mesh as ODE sees it: our arrays (ODE points at them), the trimesh data and its geom.
  struct Body;

 private:
  int n_;
  CapModel caps_;
  HierarchyUpdate update_;
  TessellatedArm tessellation_;
  std::unique_ptr<Body> arm_, object_;
};

// ODE's build configuration (dGetConfiguration), after initialising ODE once.
std::string ode_configuration();

// The family's factory (MethodFactory): "ode-opcode" with N >= 24, else nullptr. Throws
// InputError if this ODE has no OPCODE trimesh collider (a GIMPACT build would be another method).
std::unique_ptr<Method> make_ode_opcode_method(const MethodSpec& spec, CapModel caps);

}  // namespace cdecom
