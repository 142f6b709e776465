#pragma once
// Tight bounding volumes of the arm, rebuilt per configuration (design note §4.5): sub-arc
// spheres and the exact AABB of a section's backbone.
#include "cdecom/arm.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/types.h"

namespace cdecom {

struct Sphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0;
};

// Minimal sphere of the sub-arc backbone (|θℓ| ≤ π/2): centre (B0+B2)/2, radius |B2−B0|/2.
// Add w for the tube.
Sphere subarc_sphere(const SubArc& arc);

// The same for `pieces` equal arc-length pieces of the sub-arc, for finer culling only;
// out must hold `pieces` spheres. Radii carry a slack of 1e-15 (relative) against rounding.
void subarc_piece_spheres(const SubArc& arc, int pieces, Sphere* out);

// A piece of backbone lies within `radius` of the segment [a, b], its chord: the sagitta
// (1 − cos(θ/2))/|κ|, exact for bends ≤ π, written without 1/κ; plus a relative slack of 1e-15.
struct Capsule {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double radius = 0;
};

// The chord capsule of the whole sub-arc (bend ≤ π/2), without trigonometry: the sagitta is
// |P(½) − (B0+B2)/2| = ω·|B1 − (B0+B2)/2|/(1 + ω), the rational Bézier's midpoint; the slack
// (10⁻¹⁴ of the coordinates and ℓ) covers the rounding of the control points.
Capsule subarc_capsule(const SubArc& arc);

// Chord capsules of `pieces` (1 to PieceShape::kMaxPieces; more throws std::invalid_argument) equal
// arc-length pieces of the sub-arc (same pieces as the spheres).
void subarc_piece_capsules(const SubArc& arc, int pieces, Capsule* out);

// What the piece capsules of a sub-arc share with every sub-arc of the same (κ, ℓ), i.e. all
// sub-arcs of one section: the in-frame offsets of the interior piece boundaries (by a rotation
// recurrence, off the backbone by under 10⁻¹³ ℓ) and the sagitta; `slack` (10⁻¹² ℓ) bounds that
// error many times over and is added to every capsule radius, and must be added to any sphere built
// from the same boundaries.
struct PieceShape {
  static constexpr int kMaxPieces = 64;
  PieceShape() {}  // user-provided, so that value-initialisation does not zero x and z
  int pieces = 1;
  double step = 0, sag = 0, slack = 0;
  double chord = 0;  // every piece's chord length 2 sin(κ·step/2)/κ, to a few ulp
  // arc_offset(κ, (k+1)·step) for k < pieces − 1 only; the rest is left unset (not zeroed: this is
  // built per section per configuration).
  double x[kMaxPieces], z[kMaxPieces];
};
PieceShape piece_shape(double kappa, double len, int pieces);  // pieces clamped to [1, kMaxPieces]
void piece_shape(double kappa, double len, int pieces, PieceShape& out);  // the same, in place
void subarc_piece_capsules(const SubArc& arc, const PieceShape& shape, Capsule* out);

// The support of the sub-arc's backbone in direction n relative to o: max over its points x of
// n·(x − o) (bend ≤ π/2; exact for the circular arc up to rounding, without trigonometry): an end,
// or the stationary point where n·t turns from rising to falling. For |n| = 1, a half-space bound:
// every point of the backbone is within that of o along n.
double subarc_support(const SubArc& arc, const Vec3& n, const Vec3& o);

// Exact AABB of the backbone of a section with start frame F (extremes at the ends and where a
// tangent component vanishes, §4.5). Inflating by w gives the exact AABB of the round solid and
// a conservative one of the flat solid.
Eigen::AlignedBox3d section_backbone_box(const Frame& F, const Section& sec);

// The same for one sub-arc (bend ≤ π/2), without trigonometry: a tangent component changes sign at
// most once on it, and the coordinate's extreme there is B0_k + (R − sgn κ·x_k)/|κ| (max) or
// B0_k − (R + sgn κ·x_k)/|κ| (min), R = |(x_k, z_k)| of the start frame, written without cancellation.
// The union over a section's sub-arcs is its section_backbone_box (to rounding).
Eigen::AlignedBox3d subarc_backbone_box(const SubArc& arc);

}  // namespace cdecom
