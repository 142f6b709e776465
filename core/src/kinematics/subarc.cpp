#include "cdecom/kinematics/subarc.h"

#include <algorithm>
#include <cmath>

#include "cdecom/kinematics/stable_functions.h"

namespace cdecom {

Vec3 SubArc::point(double lambda) const {
  const double a = 1 - lambda;
  const double b0 = a * a, b1 = 2 * omega * lambda * a, b2 = lambda * lambda;
  return (b0 * B0 + b1 * B1 + b2 * B2) / (b0 + b1 + b2);
}

int subarc_count(double kappa, double s) {
  const double half_pi = 0.5 * std::acos(-1.0);
  const double pieces = std::ceil(std::abs(kappa * s) / half_pi);
  return std::max(1, static_cast<int>(pieces));
}

namespace {

// Sub-arc j from its end frames f0 = F·A(κ, jℓ) and f1 = F·A(κ, (j+1)ℓ). The sub-arcs of a section
// share len·tanc(θℓ/2)/2 (B1's offset along t0) and ω = cos(θℓ/2): computed once per section.
struct SubArcShape {
  double b1 = 0, omega = 1;
};
// From sin and cos of θℓ/2 (|θℓ/2| ≤ π/4): tanc = sinc/cos (to a few ulp of tan(t)/t; cos ≥ 1/√2).
SubArcShape subarc_shape(double kappa, double len, double sh, double ch) {
  const double half = 0.5 * kappa * len;
  return {0.5 * len * (sinc_from(half, sh) / ch), ch};
}
SubArcShape subarc_shape(double kappa, double len) {
  const double half = 0.5 * kappa * len;
  return subarc_shape(kappa, len, std::sin(half), std::cos(half));
}

SubArc subarc_between(const Frame& f0, const Frame& f1, double kappa, double len, int j, const SubArcShape& shape) {
  SubArc a;
  a.f0 = f0;
  a.B0 = a.f0.translation();
  a.B2 = f1.translation();
  a.t0 = a.f0.linear().col(2);
  a.t1 = f1.linear().col(2);
  a.B1 = a.B0 + shape.b1 * a.t0;
  a.omega = shape.omega;
  a.kappa = kappa;
  a.len = len;
  a.index = j;
  return a;
}

}  // namespace

SubArc make_subarc(const Frame& F, double kappa, double len, int j) {
  return subarc_between(frame_along_arc(F, kappa, j * len), frame_along_arc(F, kappa, (j + 1) * len), kappa, len, j,
                        subarc_shape(kappa, len));
}

Frame append_subarcs(const Frame& F, const Section& sec, int section_index, std::vector<SubArc>& out) {
  const int m = subarc_count(sec.kappa, sec.s);
  const double len = sec.s / m;
  // The first boundary's frame F·A(κ, ℓ) computes sin and cos of θℓ/2, which the shape shares
  // (0.5κℓ is the same double either way). With one sub-arc that boundary is the tip, at σ = s = ℓ.
  double sh, ch;
  Frame f1 = frame_along_arc(F, sec.kappa, m == 1 ? sec.s : len, sh, ch);
  const SubArcShape shape = subarc_shape(sec.kappa, len, sh, ch);
  // Sub-arc j's end frame is sub-arc j+1's start frame (the same product): computed once.
  Frame f0 = F;  // A(κ, 0) is the identity
  for (int j = 0; j < m; ++j) {
    // The last boundary at σ = s, not m·ℓ: the tip forward_kinematics has, bit for bit.
    if (j > 0) f1 = frame_along_arc(F, sec.kappa, j + 1 == m ? sec.s : (j + 1) * len);
    SubArc a = subarc_between(f0, f1, sec.kappa, len, j, shape);
    f0 = f1;
    a.w = sec.w;
    a.section = section_index;
    a.count = m;
    out.push_back(a);
  }
  return f0;
}

std::vector<SubArc> make_subarcs(const Arm& arm, const ArmFrames& frames) {
  std::vector<SubArc> out;
  out.reserve(arm.sections.size() * 2);
  for (std::size_t i = 0; i < arm.sections.size(); ++i)
    append_subarcs(frames.start[i], arm.sections[i], static_cast<int>(i), out);
  return out;
}

}  // namespace cdecom
