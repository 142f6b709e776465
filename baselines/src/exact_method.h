#pragma once
#include "cdecom/methods/method.h"
#include "cdecom/query/arm_mesh.h"

namespace cdecom {

class ExactMethod final : public Method {
 public:
  ExactMethod(CapModel caps, Traversal traversal);
  std::string name() const override;
  void prepare(const TriangleMesh& object) override;
  void set_configuration(const Arm& arm) override;
  bool collide() override;
  std::optional<double> distance() override;
  Answer collide_and_distance() override;  // one distance() query: its collision is collide()'s
  std::optional<bool> self_collide() override;      // core query/self_collision.h
  std::optional<double> self_distance() override;
  std::size_t model_bytes() const override;
  std::size_t object_bytes() const override;

 private:
  // The configuration, validated; collide() runs the one-call form on it (which builds only the
  // bounds it reads), the other queries prepare every bound once per configuration, on first use.
  const PreparedArm& prepared() const;

  CapModel caps_;
  QueryOptions options_;
  ExactObject object_;
  Arm configuration_;
  mutable PreparedArm arm_;
  mutable bool arm_ready_ = false;
};

}  // namespace cdecom
