#pragma once
// bullet-gimpact:N[:rebuild|refit] — Bullet 3.24 (double precision) GImpact: the arm tessellated
// with N triangles per section (a fixed topology per arm, arm_tessellation.h) as a
// btGImpactMeshShape, against the object as a btGImpactMeshShape built once (GImpact vs GImpact).
// All margins 0. rebuild (the paper's protocol): a new shape and box tree per configuration;
// refit: the vertices moved in place, then postUpdate() + updateBound() refit the tree.
// GImpact's tree is quantized to 16 bits over the box of the mesh it was built from, enlarged by
// 1 unit, and clamps what falls outside: a refit is correct only while the moved mesh stays in
// that box, so a configuration that leaves it is rebuilt (counted: refit_fallbacks()).
// Collision only: it reports crossing surfaces, so an arm wholly inside a closed object is missed.
#include <memory>
#include <vector>

#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/methods/method.h"

class btCollisionObject;
class btGImpactMeshShape;
class btTriangleIndexVertexArray;

namespace cdecom {

struct MethodSpec;  // method_factories.h

class BulletGImpactMethod final : public Method {
 public:
  BulletGImpactMethod(int triangles_per_section, CapModel caps, HierarchyUpdate update = HierarchyUpdate::rebuild);
  ~BulletGImpactMethod() override;
  std::string name() const override;
  void prepare(const TriangleMesh& object) override;
  void prepare_arm(const ArmDescription& arm) override { tessellation_.set_description(arm); }
  void set_configuration(const Arm& arm) override;
  bool collide() override;
  std::optional<double> distance() override { return std::nullopt; }
  std::size_t model_bytes() const override;
  std::size_t object_bytes() const override;

  // One mesh as Bullet sees it: our vertex and index arrays (Bullet only points at them), the
  // striding interface, the GImpact shape and the collision object holding it.
  struct Body;
  // For tests: the shapes (null before prepare / set_configuration).
  const btGImpactMeshShape* arm_shape() const;
  const btGImpactMeshShape* object_shape() const;
  // Refit configurations that left the tree's quantization box and were rebuilt instead.
  std::size_t refit_fallbacks() const { return refit_fallbacks_; }

 private:
  struct World;
  int n_;
  CapModel caps_;
  HierarchyUpdate update_;
  TessellatedArm tessellation_;
  std::size_t refit_fallbacks_ = 0;
  std::unique_ptr<World> world_;
  std::unique_ptr<Body> arm_, object_;
};

// The family's factory (MethodFactory): "bullet-gimpact" with N >= 24, else nullptr.
std::unique_ptr<Method> make_bullet_gimpact_method(const MethodSpec& spec, CapModel caps);

}  // namespace cdecom
