// Arm bounding volumes (design note §4.5).
#include "cdecom/bvh/arm_bounds.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cdecom/kinematics/forward.h"
#include "cdecom/kinematics/stable_functions.h"

namespace cdecom {

Sphere subarc_sphere(const SubArc& arc) {
  Sphere s;
  s.centre = 0.5 * (arc.B0 + arc.B2);
  s.radius = 0.5 * (arc.B2 - arc.B0).norm() * (1 + 1e-15) + 1e-15 * s.centre.cwiseAbs().maxCoeff();
  return s;
}

Capsule subarc_capsule(const SubArc& arc) {
  Capsule c;
  c.a = arc.B0, c.b = arc.B2;
  const Vec3 m = 0.5 * (arc.B0 + arc.B2);
  const double scale = arc.B0.cwiseAbs().maxCoeff() + arc.B2.cwiseAbs().maxCoeff() + arc.len;
  c.radius = arc.omega * (arc.B1 - m).norm() / (1 + arc.omega) * (1 + 1e-12) + 1e-14 * scale;
  return c;
}

void subarc_piece_spheres(const SubArc& arc, int pieces, Sphere* out) {
  if (pieces <= 1) {
    out[0] = subarc_sphere(arc);
    return;
  }
  // Piece k spans arc length [kℓ/P, (k+1)ℓ/P]; the chord-midpoint sphere is minimal for any
  // bend ≤ π, so it bounds the piece.
  const double step = arc.len / pieces;
  Vec3 a = arc.B0;
  for (int k = 0; k < pieces; ++k) {
    const Vec3 b = k + 1 == pieces ? arc.B2 : backbone_point(arc.f0, arc.kappa, (k + 1) * step);
    out[k].centre = 0.5 * (a + b);
    out[k].radius = 0.5 * (b - a).norm() * (1 + 1e-15) + 1e-15 * out[k].centre.cwiseAbs().maxCoeff();
    a = b;
  }
}

PieceShape piece_shape(double kappa, double len, int pieces) {
  PieceShape p;
  piece_shape(kappa, len, pieces, p);
  return p;
}

void piece_shape(double kappa, double len, int pieces, PieceShape& p) {
  p.pieces = std::clamp(pieces, 1, PieceShape::kMaxPieces);
  p.step = len / p.pieces;
  // Sagitta (1 − cos(κL/2))/|κ| = (L/2)|sin(κL/4)| sinc(κL/4): no cancellation, no 1/κ.
  // One sine-cosine pair of q = θ/4 for everything: sin and cos of θ/2 and θ by the double-angle
  // formulas (a few ulp each, far below `slack`; tests/core/test_bvh).
  const double q = 0.25 * kappa * p.step, sq = std::sin(q), cq = std::cos(q);
  p.sag = 0.5 * p.step * std::abs(sq) * sinc_from(q, sq);
  // Boundary k+1 = boundary k + the first piece's offset turned by the tangent angle kκ·step (the
  // backbone is a rotated copy of itself): one arc_offset and one sincos instead of two sines per
  // boundary. The rotation recurrence errs by O(k) ulp per step, the offsets by about 1.5·10⁻¹⁴ ℓ
  // at 64 pieces (tests/core/test_bvh); `slack` = 10⁻¹² ℓ, added to every radius built from them,
  // covers that more than sixty times over.
  const double theta = kappa * p.step, h = 0.5 * theta, sh = 2 * sq * cq, ch = (cq - sq) * (cq + sq);
  const double sd = 2 * sh * ch, cd = (ch - sh) * (ch + sh);
  // arc_offset(κ, step) written out so that Z = step·sinc(θ) reuses sin θ (same formulas).
  const Vec3 c(-p.step * sh * sinc_from(h, sh), 0.0, p.step * sinc_from(theta, sd));
  p.chord = p.step * sinc_from(h, sh);
  double ck = 1, sk = 0, x = 0, z = 0;
  for (int k = 0; k + 1 < p.pieces; ++k) {
    x += ck * c.x() - sk * c.z();
    z += sk * c.x() + ck * c.z();
    p.x[k] = x, p.z[k] = z;
    const double cn = ck * cd - sk * sd;
    sk = sk * cd + ck * sd;
    ck = cn;
  }
  p.slack = 1e-12 * len;
}

void subarc_piece_capsules(const SubArc& arc, const PieceShape& shape, Capsule* out) {
  const int n = shape.pieces;
  // backbone_point(f0, κ, σ) = origin + X(σ)·x + Z(σ)·z, with the shared offsets.
  const Vec3 o = arc.f0.translation(), x = arc.f0.linear().col(0), z = arc.f0.linear().col(2);
  Vec3 a = arc.B0;
  for (int k = 0; k < n; ++k) {
    const Vec3 b = k + 1 == n ? arc.B2 : Vec3(o + shape.x[k] * x + shape.z[k] * z);
    out[k].a = a;
    out[k].b = b;
    out[k].radius = shape.sag * (1 + 1e-12) + 1e-15 * (a.cwiseAbs().maxCoeff() + shape.step) + shape.slack;
    a = b;
  }
}

void subarc_piece_capsules(const SubArc& arc, int pieces, Capsule* out) {
  if (pieces > PieceShape::kMaxPieces) throw std::invalid_argument("subarc_piece_capsules: more than 64 pieces");
  subarc_piece_capsules(arc, piece_shape(arc.kappa, arc.len, pieces), out);
}

Eigen::AlignedBox3d section_backbone_box(const Frame& F, const Section& sec) {
  Eigen::AlignedBox3d box;
  box.extend(F.translation());
  box.extend(backbone_point(F, sec.kappa, sec.s));
  const double theta = sec.kappa * sec.s;
  if (theta == 0) return box;
  const double lo = std::min(0.0, theta), hi = std::max(0.0, theta);
  const double pi = std::acos(-1.0);
  const Vec3 x = F.linear().col(0), z = F.linear().col(2);
  for (int k = 0; k < 3; ++k) {
    // The k-th tangent component −sinθ x_k + cosθ z_k vanishes at θ* = atan2(z_k, x_k) + mπ.
    const double base = std::atan2(z[k], x[k]);
    const double m0 = std::floor((lo - base) / pi), m1 = std::ceil((hi - base) / pi);
    for (double m = m0; m <= m1; m += 1) {
      const double t = base + m * pi;
      if (t > lo && t < hi) box.extend(backbone_point(F, sec.kappa, t / sec.kappa));
    }
  }
  return box;
}

namespace {

// n·(x − B0) at the stationary point of a direction whose start-frame components are (n_x, n_z)
// (x the outward normal, z the tangent), where n·t turns from rising to falling: in the frame
// n·(x − B0) = (n_x(cos φ − 1) + n_z sin φ)/κ, φ = κσ, whose maximum there is (R − s)/|κ| with
// R = |(n_x, n_z)|, s = sgn κ·n_x, written n_z²/(R + s) when s > 0 (no cancellation as κ → 0).
inline double stationary_rise(double nx, double nz, double kappa) {
  const double s = kappa > 0 ? nx : -nx, R = std::hypot(nx, nz);
  return (s > 0 ? nz * nz / (R + s) : R - s) * (1 / std::abs(kappa));
}

}  // namespace

double subarc_support(const SubArc& arc, const Vec3& n, const Vec3& o) {
  const double h0 = n.dot(arc.B0 - o), h = std::max(h0, n.dot(arc.B2 - o));
  if (!(n.dot(arc.t0) > 0 && n.dot(arc.t1) < 0) || arc.kappa == 0) return h;
  return std::max(h, h0 + stationary_rise(n.dot(arc.f0.linear().col(0)), n.dot(arc.t0), arc.kappa));
}

Eigen::AlignedBox3d subarc_backbone_box(const SubArc& arc) {
  Eigen::AlignedBox3d box;
  box.extend(arc.B0);
  box.extend(arc.B2);
  if (arc.kappa == 0) return box;
  const Vec3 x = arc.f0.linear().col(0), z = arc.f0.linear().col(2);
  for (int k = 0; k < 3; ++k) {
    const double g0 = arc.t0[k], g1 = arc.t1[k];  // dB_k/dσ at the ends
    if (g0 > 0 && g1 < 0)  // rises then falls: the maximum
      box.max()[k] = std::max(box.max()[k], arc.B0[k] + stationary_rise(x[k], z[k], arc.kappa));
    else if (g0 < 0 && g1 > 0)  // falls then rises: the minimum, the maximum along −e_k
      box.min()[k] = std::min(box.min()[k], arc.B0[k] - stationary_rise(-x[k], -z[k], arc.kappa));
  }
  return box;
}

}  // namespace cdecom
