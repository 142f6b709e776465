// Motion methods (motion_method.h): the certified test of motion-and-planning.md §3 and the
// discrete validator every planner uses, composed with any configuration method.
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "cdecom/error.h"
#include "cdecom/methods/method.h"
#include "cdecom/methods/motion_method.h"
#include "cdecom/motion/certified_motion.h"
#include "cdecom/motion/motion_bound.h"
#include "cdecom/query/self_collision.h"

namespace cdecom {

namespace {

class CertifiedMotionMethod final : public MotionMethod {
 public:
  CertifiedMotionMethod(CapModel caps, bool self) : caps_(caps), object_(prepare_object(TriangleMesh{})) {
    options_.self_collision = self;
  }
  std::string name() const override { return "certified"; }
  void prepare(const TriangleMesh& object) override { object_ = prepare_object(object); }
  MotionVerdict check(const Arm& q0, const Arm& q1) override {
    const MotionCheckResult r = check_motion(q0, q1, caps_, object_, options_);
    MotionVerdict v;
    v.collision = r.collision;
    if (r.collision) v.witness_tau = r.witness_tau;
    else v.clearance_bound = r.clearance_bound;
    v.exhausted = r.exhausted;
    v.queries = r.queries;
    return v;
  }

 private:
  CapModel caps_;
  ExactObject object_;
  MotionCheckOptions options_;
};

class DiscreteMotionMethod final : public MotionMethod {
 public:
  DiscreteMotionMethod(std::string name, double R, std::unique_ptr<Method> method, CapModel caps, bool self)
      : name_(std::move(name)), states_(discrete_states(R)), method_(std::move(method)), caps_(caps), self_(self) {}
  std::string name() const override { return name_; }
  void prepare(const TriangleMesh& object) override {
    method_->prepare(object);
    has_object_ = true;
  }
  void prepare_arm(const ArmDescription& arm) override { method_->prepare_arm(arm); }
  MotionVerdict check(const Arm& q0, const Arm& q1) override {
    validate_motion(q0, q1, caps_);
    MotionVerdict v;
    const std::size_t segments = states_ - 1;
    for (std::size_t k = 0; k <= segments; ++k) {
      const double tau = static_cast<double>(k) / static_cast<double>(segments);
      interpolate(q0, q1, tau, q_);
      ++v.queries;
      bool hit = false;
      if (has_object_) {
        method_->set_configuration(q_);
        hit = method_->collide();
      }
      if (!hit && self_) hit = self_collide(q_, caps_);
      if (hit) {
        v.collision = true;
        v.witness_tau = tau;
        return v;
      }
    }
    return v;
  }

 private:
  std::string name_;
  std::size_t states_;
  std::unique_ptr<Method> method_;
  CapModel caps_;
  bool self_ = false, has_object_ = false;
  Arm q_;
};

}  // namespace

std::size_t discrete_states(double R) {
  // ⌈1/R⌉ segments; the tiny slack keeps 1/0.01 = 100 (not 101) despite rounding of R.
  return static_cast<std::size_t>(std::ceil(1.0 / R - 1e-9)) + 1;
}

double motion_length(const Arm& q0, const Arm& q1) {
  double sum = 0;
  for (std::size_t i = 0; i < q0.sections.size() && i < q1.sections.size(); ++i) {
    const Section& a = q0.sections[i];
    const Section& b = q1.sections[i];
    sum += (b.kappa - a.kappa) * (b.kappa - a.kappa) + (b.s - a.s) * (b.s - a.s) + (b.phi - a.phi) * (b.phi - a.phi);
  }
  return std::sqrt(sum);
}

std::unique_ptr<MotionMethod> make_motion_method(const std::string& spec, CapModel caps, bool self_collision) {
  if (spec == "certified") return std::make_unique<CertifiedMotionMethod>(caps, self_collision);
  const std::string prefix = "discrete:";
  if (spec.rfind(prefix, 0) == 0) {
    const std::size_t colon = spec.find(':', prefix.size());
    const std::string r_text = spec.substr(prefix.size(), colon == std::string::npos ? std::string::npos
                                                                                     : colon - prefix.size());
    const std::string inner = colon == std::string::npos ? "exact" : spec.substr(colon + 1);
    char* end = nullptr;
    errno = 0;
    const double R = std::strtod(r_text.c_str(), &end);
    if (r_text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(R) || !(R > 0) || R > 1 || R < 1e-6)
      throw InputError("--method '" + spec + "': R after 'discrete:' must be a number in [1e-6, 1] (a fraction of the "
                       "motion's length), e.g. discrete:0.01");
    if (inner.empty()) throw InputError("--method '" + spec + "': empty method after 'discrete:R:'");
    if (inner.rfind("certified", 0) == 0 || inner.rfind("discrete", 0) == 0)
      throw InputError("--method '" + spec + "': discrete:R composes with a configuration method, not a motion method");
    return std::make_unique<DiscreteMotionMethod>(spec, R, make_method(inner, caps), caps, self_collision);
  }
  throw InputError("--method '" + spec + "': unknown motion method (known: certified, discrete:R[:METHOD] with METHOD "
                   "any configuration method, e.g. discrete:0.01:exact)");
}

}  // namespace cdecom
