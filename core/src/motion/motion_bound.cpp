#include "cdecom/motion/motion_bound.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cdecom/error.h"

namespace cdecom {

void validate_motion(const Arm& q0, const Arm& q1, CapModel caps) {
  if (q0.sections.size() != q1.sections.size())
    throw InputError("motion: the end configurations have " + std::to_string(q0.sections.size()) + " and " +
                     std::to_string(q1.sections.size()) + " sections; a motion joins two configurations of one arm");
  for (std::size_t i = 0; i < q0.sections.size(); ++i)
    if (q0.sections[i].w != q1.sections[i].w)
      throw InputError("motion: section " + std::to_string(i + 1) +
                       ": the radius differs between the ends; a motion changes only kappa, s and phi");
  if (q0.base.matrix() != q1.base.matrix())
    throw InputError("motion: the base pose differs between the ends; a moving base is not modelled (§2)");
  try {
    validate_arm(q0, caps);
  } catch (const InputError& e) {
    throw InputError(std::string("motion start: ") + e.what());
  }
  try {
    validate_arm(q1, caps);
  } catch (const InputError& e) {
    throw InputError(std::string("motion end: ") + e.what());
  }
}

void interpolate(const Arm& q0, const Arm& q1, double tau, Arm& out) {
  out.base = q0.base;
  out.sections.resize(q0.sections.size());
  for (std::size_t i = 0; i < q0.sections.size(); ++i) {
    const Section& a = q0.sections[i];
    const Section& b = q1.sections[i];
    Section& o = out.sections[i];
    // a + τ(b − a) returns the ends exactly at τ = 0 and τ = 1.
    o.kappa = tau == 1.0 ? b.kappa : a.kappa + tau * (b.kappa - a.kappa);
    o.s = tau == 1.0 ? b.s : a.s + tau * (b.s - a.s);
    o.phi = tau == 1.0 ? b.phi : a.phi + tau * (b.phi - a.phi);
    o.w = a.w;
  }
}

Arm interpolate(const Arm& q0, const Arm& q1, double tau) {
  Arm out;
  interpolate(q0, q1, tau, out);
  return out;
}

double motion_bound(const Arm& q0, const Arm& q1) {
  const std::size_t n = q0.sections.size();
  // R[i]: bound on |x − p_{i−1}| for every point of sections ≥ i (§2), with s at its larger end.
  std::vector<double> R(n + 1, 0.0);
  double length = 0, wmax = 0;
  for (std::size_t k = n; k-- > 0;) {
    length += std::max(q0.sections[k].s, q1.sections[k].s);
    wmax = std::max(wmax, q0.sections[k].w);
    R[k] = length + wmax;
  }
  double M = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Section& a = q0.sections[i];
    const Section& b = q1.sections[i];
    const double s = std::max(a.s, b.s), k = std::max(std::abs(a.kappa), std::abs(b.kappa));
    const double reach = std::max(a.w, R[i + 1]);  // own offsets, or the points after section i
    M += R[i] * std::abs(b.phi - a.phi);
    M += (1.0 + k * reach) * std::abs(b.s - a.s);
    M += (0.5 * s * s + s * reach) * std::abs(b.kappa - a.kappa);
  }
  return M;
}

}  // namespace cdecom
