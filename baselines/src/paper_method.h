#pragma once
#include "cdecom/methods/method.h"

namespace cdecom {

// The 2012 paper's algorithm as published (core/paper): flat caps by construction, no distance,
// no object hierarchy (it loops over every face, as the paper measured it).
class PaperMethod final : public Method {
 public:
  std::string name() const override { return "paper"; }
  void prepare(const TriangleMesh& object) override { object_ = object; }
  void set_configuration(const Arm& arm) override;
  bool collide() override;
  std::optional<double> distance() override { return std::nullopt; }
  // The paper's Table I: the exact model is its 3 parameters per section.
  std::size_t model_bytes() const override { return arm_.sections.size() * 3 * sizeof(double); }
  std::size_t object_bytes() const override { return object_.bytes(); }

 private:
  TriangleMesh object_;
  Arm arm_;
};

}  // namespace cdecom
