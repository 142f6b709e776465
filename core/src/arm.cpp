#include "cdecom/arm.h"

#include <cmath>
#include <sstream>
#include <string>

#include "cdecom/error.h"

namespace cdecom {

const char* to_string(CapModel caps) { return caps == CapModel::flat ? "flat" : "round"; }

CapModel cap_model_from_string(const std::string& name) {
  if (name == "flat") return CapModel::flat;
  if (name == "round") return CapModel::round;
  throw InputError("--caps '" + name + "': cap model must be 'flat' or 'round'");
}

namespace {
void fail(std::size_t i, const std::string& rule, double value) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "section " << i + 1 << ": " << rule << " (got " << value << ")";
  throw InputError(msg.str());
}
}  // namespace

void validate_arm(const Arm& arm, CapModel caps) {
  if (arm.sections.empty()) throw InputError("arm: at least one section is required");
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& sec = arm.sections[i];
    if (!std::isfinite(sec.kappa)) fail(i, "curvature kappa must be finite", sec.kappa);
    if (!std::isfinite(sec.s)) fail(i, "length s must be finite", sec.s);
    if (!std::isfinite(sec.phi)) fail(i, "orientation phi must be finite", sec.phi);
    if (!std::isfinite(sec.w)) fail(i, "radius w must be finite", sec.w);
    if (!(sec.s > 0)) fail(i, "length s must be > 0", sec.s);
    if (!(sec.w > 0)) fail(i, "radius w must be > 0", sec.w);
    // Design note §2: with |kappa| w >= 1 the end discs cross the torus axis and the flat solid folds.
    if (caps == CapModel::flat && !(std::abs(sec.kappa) * sec.w < 1))
      fail(i, "flat caps need |kappa|*w < 1 (use --caps round for this bend)",
           std::abs(sec.kappa) * sec.w);
  }
  if (!arm.base.matrix().allFinite()) throw InputError("arm: base pose must be finite");
}

void validate_arms(const std::vector<Arm>& arms, CapModel caps) {
  for (std::size_t k = 0; k < arms.size(); ++k) {
    try {
      validate_arm(arms[k], caps);
    } catch (const InputError& e) {
      throw InputError("configuration " + std::to_string(k + 1) + ": " + e.what());
    }
  }
}

}  // namespace cdecom
