#pragma once
// Sub-arcs: every section split into m = max(1, ceil(|Θ|/(π/2))) equal pieces of bend ≤ 90°, each an
// exact rational quadratic Bézier curve with centre-free control data (design note §1 "Sub-arcs").
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/types.h"

namespace cdecom {

struct SubArc {
  Frame f0;        // frame at the sub-arc start: origin B0, z = tangent t0, y = torus-axis direction
  Vec3 B0, B1, B2;  // Bézier control points; B1 = B0 + (ℓ/2) tanc(θℓ/2) t0
  Vec3 t0, t1;      // unit tangents at B0 and B2
  double omega = 1;  // middle weight cos(θℓ/2) ∈ [1/√2, 1]
  double kappa = 0;  // signed curvature
  double len = 0;    // arc length ℓ
  double w = 0;      // tube radius of the owning section
  int section = 0;   // index of the owning section (0-based)
  int index = 0;     // j within the section
  int count = 1;     // m, the number of sub-arcs of the owning section

  Vec3 point(double lambda) const;  // B(λ) = N(λ)/D(λ), λ ∈ [0, 1]
};

// Sub-arc j of length `len` of an arc of curvature kappa whose start frame is F (computed directly
// as F·A(κ, j·len), §1); |κ·len| ≤ π/2 is the caller's promise. section/index/count/w are left 0.
SubArc make_subarc(const Frame& F, double kappa, double len, int j);

// Number of sub-arcs for a section of bend |kappa*s| (at least 1).
int subarc_count(double kappa, double s);

// The sub-arcs of one section whose start frame is F (each computed directly as F·A(κ, jℓ)); returns
// the tip frame F·A(κ, s), where the last sub-arc ends and the next section starts: bit for bit
// frame_along_arc(F, κ, s), as forward_kinematics has it.
Frame append_subarcs(const Frame& F, const Section& sec, int section_index, std::vector<SubArc>& out);

// All sub-arcs of the arm, in section order.
std::vector<SubArc> make_subarcs(const Arm& arm, const ArmFrames& frames);

}  // namespace cdecom
