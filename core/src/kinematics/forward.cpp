#include "cdecom/kinematics/forward.h"

#include <cmath>

#include "cdecom/kinematics/stable_functions.h"

namespace cdecom {

Vec3 arc_offset(double kappa, double sigma) {
  const double theta = kappa * sigma;
  // (cos θ − 1)/κ = −σ sin(θ/2) sinc(θ/2): the 1 − cos cancellation removed (§1).
  const double X = -sigma * std::sin(0.5 * theta) * sinc(0.5 * theta);
  const double Z = sigma * sinc(theta);
  return {X, 0.0, Z};
}

Frame arc_transform(double kappa, double sigma) {
  const double theta = kappa * sigma;
  const double c = std::cos(theta), s = std::sin(theta);
  Frame A = Frame::Identity();
  // R_y(−θ): the tangent turns from z toward −x for κ > 0.
  A.linear() << c, 0.0, -s,  //
      0.0, 1.0, 0.0,         //
      s, 0.0, c;
  A.translation() = arc_offset(kappa, sigma);
  return A;
}

Frame section_transform(double kappa, double sigma, double phi) {
  return Frame(Eigen::AngleAxisd(phi, Vec3::UnitZ())) * arc_transform(kappa, sigma);
}

ArmFrames forward_kinematics(const Arm& arm) {
  ArmFrames frames;
  const std::size_t n = arm.sections.size();
  frames.start.reserve(n);
  frames.tip.reserve(n);
  Frame G = arm.base;
  for (std::size_t i = 0; i < n; ++i) {
    const Section& sec = arm.sections[i];
    // Rz(φ_i) moves neither origin nor z, so sections join tangentially (§1 "Chain").
    Frame F = G * Frame(Eigen::AngleAxisd(sec.phi, Vec3::UnitZ()));
    // Re-orthonormalise so long chains do not drift (§1).
    const Eigen::HouseholderQR<Mat3> qr(F.linear());
    Mat3 Q = qr.householderQ();
    const Mat3 Rr = qr.matrixQR().triangularView<Eigen::Upper>();
    for (int k = 0; k < 3; ++k)
      if (Rr(k, k) < 0) Q.col(k) = -Q.col(k);
    F.linear() = Q;
    frames.start.push_back(F);
    G = F * arc_transform(sec.kappa, sec.s);
    frames.tip.push_back(G);
  }
  return frames;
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
