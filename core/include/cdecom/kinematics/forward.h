#pragma once
// Forward kinematics of a multi-section constant-curvature arm in the paper's conventions,
// with the centre-free formulas of design note §1: no branch at kappa = 0, no 1/kappa anywhere.
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/types.h"

namespace cdecom {

// In-plane backbone offset (X, Z) at arc length sigma: X = (cos(k sigma) - 1)/k, Z = sin(k sigma)/k,
// evaluated stably (§1). Returned as (X, 0, Z) in the section's start frame.
Vec3 arc_offset(double kappa, double sigma);

// A(kappa, sigma): the frame at arc length sigma expressed in the section's start frame.
Frame arc_transform(double kappa, double sigma);

// F · A(kappa, sigma), the frame at arc length sigma of a section starting at F, without the
// general product: A turns about y and moves in the xz-plane, so only F's x and z columns mix.
Frame frame_along_arc(const Frame& F, double kappa, double sigma);
// The same, also giving sin and cos of κσ/2, which it computes anyway (the sub-arcs' shape needs them).
Frame frame_along_arc(const Frame& F, double kappa, double sigma, double& sin_half, double& cos_half);

// T(kappa, sigma, phi) = Rz(phi) A(kappa, sigma): from the previous tip frame to this tip frame.
Frame section_transform(double kappa, double sigma, double phi);

// F_i from the previous tip frame E_{i−1} (the base for i = 0): E_{i−1}·Rz(φ_i), re-orthonormalised
// (§1 "Chain"). The step forward_kinematics takes per section.
Frame section_start_frame(const Frame& previous_tip, double phi);

// Frames of every section: start[i] = F_i (origin p_{i-1}, z tangent, x toward the bend's outside
// for kappa > 0, y the torus axis direction) and tip[i] = E_i = F_i A(kappa_i, s_i).
struct ArmFrames {
  std::vector<Frame> start;
  std::vector<Frame> tip;
};

ArmFrames forward_kinematics(const Arm& arm);
// The same into `frames`, reusing its storage (no allocation once it has held as many sections).
void forward_kinematics(const Arm& arm, ArmFrames& frames);

// Backbone point P_i(sigma) and unit tangent T_i(sigma) of a section whose start frame is F.
Vec3 backbone_point(const Frame& F, double kappa, double sigma);
Vec3 backbone_tangent(const Frame& F, double kappa, double sigma);

}  // namespace cdecom
