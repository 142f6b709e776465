#pragma once
// bullet-gimpact:N — Bullet 3.24 (double precision) GImpact: the arm tessellated with N triangles
// per section as a btGImpactMeshShape rebuilt per configuration, against the object as a
// btGImpactMeshShape built once (GImpact vs GImpact). All margins 0. Collision only: it reports
// crossing surfaces, so an arm wholly inside a closed object is missed.
#include <memory>
#include <vector>

#include "cdecom/methods/method.h"

class btCollisionObject;
class btGImpactMeshShape;
class btTriangleIndexVertexArray;

namespace cdecom {

class BulletGImpactMethod final : public Method {
 public:
  BulletGImpactMethod(int triangles_per_section, CapModel caps);
  ~BulletGImpactMethod() override;
  std::string name() const override;
  void prepare(const TriangleMesh& object) override;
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

 private:
  struct World;
  int n_;
  CapModel caps_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Body> arm_, object_;
};

// The family's factory (MethodFactory): "bullet-gimpact" with N >= 24, else nullptr.
std::unique_ptr<Method> make_bullet_gimpact_method(const std::string& name, int n, bool has_resolution, CapModel caps);

}  // namespace cdecom
