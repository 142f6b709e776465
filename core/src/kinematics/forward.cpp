#include "cdecom/kinematics/forward.h"

#include <cmath>

#include "cdecom/kinematics/stable_functions.h"

namespace cdecom {

namespace {

// The turn by θ = κσ from one sine-cosine pair of θ/2: sin θ = 2 sin(θ/2) cos(θ/2) and
// cos θ = (cos(θ/2) − sin(θ/2))(cos(θ/2) + sin(θ/2)), a few ulp from libm's (absolute), and the
// offset (X, 0, Z) reusing sin(θ/2) and sin θ: (cos θ − 1)/κ = −σ sin(θ/2) sinc(θ/2), the 1 − cos
// cancellation removed (§1). One libm call where sin θ, cos θ and sin(θ/2) took two.
struct Turn {
  double c, s, sin_half, cos_half;
  Vec3 offset;
};
Turn turn(double kappa, double sigma) {
  const double theta = kappa * sigma, h = 0.5 * theta, sh = std::sin(h), ch = std::cos(h);
  Turn t;
  t.sin_half = sh, t.cos_half = ch;
  t.s = 2 * sh * ch;
  t.c = (ch - sh) * (ch + sh);
  t.offset = {-sigma * sh * sinc_from(h, sh), 0.0, sigma * sinc_from(theta, t.s)};
  return t;
}

// v/|v| for the Gram–Schmidt columns. Within 1e-8 of unit length (every frame but a sloppy base)
// one Newton step for 1/√(|v|²), 1.5 − |v|²/2, is off by 3ε²/8 < 4e-17 (ε = |v|² − 1): rounding
// level, without the sqrt and the division, which sit on the chain's critical path.
template <class Column>
void normalize_near_unit(Column&& v) {
  const double n2 = v.squaredNorm();
  if (std::abs(n2 - 1) < 1e-8)
    v *= 1.5 - 0.5 * n2;
  else
    v /= std::sqrt(n2);
}

}  // namespace

Vec3 arc_offset(double kappa, double sigma) { return turn(kappa, sigma).offset; }

Frame arc_transform(double kappa, double sigma) {
  const Turn t = turn(kappa, sigma);
  const double c = t.c, s = t.s;
  Frame A = Frame::Identity();
  // R_y(−θ): the tangent turns from z toward −x for κ > 0.
  A.linear() << c, 0.0, -s,  //
      0.0, 1.0, 0.0,         //
      s, 0.0, c;
  A.translation() = t.offset;
  return A;
}

Frame frame_along_arc(const Frame& F, double kappa, double sigma) {
  double sh, ch;
  return frame_along_arc(F, kappa, sigma, sh, ch);
}

Frame frame_along_arc(const Frame& F, double kappa, double sigma, double& sin_half, double& cos_half) {
  const Turn t = turn(kappa, sigma);
  sin_half = t.sin_half, cos_half = t.cos_half;
  const double c = t.c, s = t.s;
  const Vec3& off = t.offset;
  const Vec3 x = F.linear().col(0), z = F.linear().col(2);
  Frame G;
  G.linear().col(0) = c * x + s * z;
  G.linear().col(1) = F.linear().col(1);
  G.linear().col(2) = c * z - s * x;
  G.translation() = F.translation() + off.x() * x + off.z() * z;
  G.makeAffine();
  return G;
}

Frame section_transform(double kappa, double sigma, double phi) {
  return Frame(Eigen::AngleAxisd(phi, Vec3::UnitZ())) * arc_transform(kappa, sigma);
}

ArmFrames forward_kinematics(const Arm& arm) {
  ArmFrames frames;
  forward_kinematics(arm, frames);
  return frames;
}

Frame section_start_frame(const Frame& previous_tip, double phi) {
  const Frame& G = previous_tip;
  // Rz(φ_i) moves neither origin nor z, so sections join tangentially (§1 "Chain").
  // G·Rz(φ) directly: only G's x and y columns mix.
  Frame F = G;
  const double cp = std::cos(phi), sp = std::sin(phi);
  F.linear().col(0) = cp * G.linear().col(0) + sp * G.linear().col(1);
  F.linear().col(1) = cp * G.linear().col(1) - sp * G.linear().col(0);
  // Re-orthonormalise so long chains do not drift (§1): the Q of F = QR with R's diagonal
  // positive, which is unique, by modified Gram–Schmidt (a Householder QR gives the same Q up to
  // rounding at a tenth of the cost; F is orthonormal to rounding, so nothing is ill-conditioned).
  Mat3 Q = F.linear();
  normalize_near_unit(Q.col(0));
  Q.col(1) -= Q.col(0).dot(Q.col(1)) * Q.col(0);
  normalize_near_unit(Q.col(1));
  Q.col(2) -= Q.col(0).dot(Q.col(2)) * Q.col(0);
  Q.col(2) -= Q.col(1).dot(Q.col(2)) * Q.col(1);
  normalize_near_unit(Q.col(2));
  F.linear() = Q;
  return F;
}

void forward_kinematics(const Arm& arm, ArmFrames& frames) {
  const std::size_t n = arm.sections.size();
  frames.start.clear();
  frames.tip.clear();
  frames.start.reserve(n);
  frames.tip.reserve(n);
  Frame G = arm.base;
  for (std::size_t i = 0; i < n; ++i) {
    const Section& sec = arm.sections[i];
    const Frame F = section_start_frame(G, sec.phi);
    frames.start.push_back(F);
    G = frame_along_arc(F, sec.kappa, sec.s);
    frames.tip.push_back(G);
  }
}

Vec3 backbone_point(const Frame& F, double kappa, double sigma) {
  const Vec3 off = arc_offset(kappa, sigma);
  return F.translation() + off.x() * F.linear().col(0) + off.z() * F.linear().col(2);
}

Vec3 backbone_tangent(const Frame& F, double kappa, double sigma) {
  const double theta = kappa * sigma;
  return -std::sin(theta) * F.linear().col(0) + std::cos(theta) * F.linear().col(2);
}

}  // namespace cdecom
