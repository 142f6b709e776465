#include "cdecom/kinematics/forward.h"

#include <cmath>

#include "cdecom/kinematics/stable_functions.h"

namespace cdecom {

namespace {

// arc_offset given sin θ, θ = κσ, already computed (the same value).
Vec3 arc_offset_from(double kappa, double sigma, double sin_theta) {
  const double theta = kappa * sigma;
  // (cos θ − 1)/κ = −σ sin(θ/2) sinc(θ/2): the 1 − cos cancellation removed (§1). sin(θ/2) is
  // evaluated once and shared with the sinc (the same value sinc(θ/2) would compute).
  const double h = 0.5 * theta, sh = std::sin(h);
  const double X = -sigma * sh * sinc_from(h, sh);
  const double Z = sigma * sinc_from(theta, sin_theta);
  return {X, 0.0, Z};
}

}  // namespace

Vec3 arc_offset(double kappa, double sigma) { return arc_offset_from(kappa, sigma, std::sin(kappa * sigma)); }

Frame arc_transform(double kappa, double sigma) {
  const double theta = kappa * sigma;
  const double c = std::cos(theta), s = std::sin(theta);
  Frame A = Frame::Identity();
  // R_y(−θ): the tangent turns from z toward −x for κ > 0.
  A.linear() << c, 0.0, -s,  //
      0.0, 1.0, 0.0,         //
      s, 0.0, c;
  A.translation() = arc_offset_from(kappa, sigma, s);
  return A;
}

Frame frame_along_arc(const Frame& F, double kappa, double sigma) {
  const double theta = kappa * sigma, c = std::cos(theta), s = std::sin(theta);
  const Vec3 off = arc_offset_from(kappa, sigma, s);  // one sine of θ for the turn and the offset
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

void forward_kinematics(const Arm& arm, ArmFrames& frames) {
  const std::size_t n = arm.sections.size();
  frames.start.clear();
  frames.tip.clear();
  frames.start.reserve(n);
  frames.tip.reserve(n);
  Frame G = arm.base;
  for (std::size_t i = 0; i < n; ++i) {
    const Section& sec = arm.sections[i];
    // Rz(φ_i) moves neither origin nor z, so sections join tangentially (§1 "Chain").
    // G·Rz(φ) directly: only G's x and y columns mix.
    Frame F = G;
    const double cp = std::cos(sec.phi), sp = std::sin(sec.phi);
    F.linear().col(0) = cp * G.linear().col(0) + sp * G.linear().col(1);
    F.linear().col(1) = cp * G.linear().col(1) - sp * G.linear().col(0);
    // Re-orthonormalise so long chains do not drift (§1): the Q of F = QR with R's diagonal
    // positive, which is unique, by modified Gram–Schmidt (a Householder QR gives the same Q up to
    // rounding at a tenth of the cost; F is orthonormal to rounding, so nothing is ill-conditioned).
    Mat3 Q = F.linear();
    Q.col(0).normalize();
    Q.col(1) -= Q.col(0).dot(Q.col(1)) * Q.col(0);
    Q.col(1).normalize();
    Q.col(2) -= Q.col(0).dot(Q.col(2)) * Q.col(0);
    Q.col(2) -= Q.col(1).dot(Q.col(2)) * Q.col(1);
    Q.col(2).normalize();
    F.linear() = Q;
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
