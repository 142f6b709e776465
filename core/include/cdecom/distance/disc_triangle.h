#pragma once
// Distance between a closed disc and a closed triangle, for the exact flat-cap clearance
// (design note §4.4 "Flat clearance"): 0 if an edge of T crosses the disc, else the minimum of the
// vertex–disc distances δ_D and the kernel §4.1 applied to the rim as 4 quarter-arcs.
#include <array>
#include <limits>

#include "cdecom/distance/point_disc.h"
#include "cdecom/kinematics/subarc.h"

namespace cdecom {

struct DiscTriangleResult {
  double distance = 0;
  Vec3 on_disc = Vec3::Zero();
  Vec3 on_triangle = Vec3::Zero();
};

// The rim of the disc as 4 exact quarter-circle sub-arcs (κ = 1/w, ω = cos(π/4)).
// Precondition: unit normal, radius > 0.
std::array<SubArc, 4> disc_rim(const Disc& disc);

// rim must be disc_rim(disc); passing it lets callers build it once per configuration.
// The cut form, as the kernel's (subarc_triangle.h): only distances ≤ upper (≥ 0) matter. When the
// distance is ≤ upper the result is exactly the uncut one; otherwise its distance is > upper.
DiscTriangleResult distance_disc_triangle(const Disc& disc, const std::array<SubArc, 4>& rim,
                                          const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                          double upper = std::numeric_limits<double>::infinity());

// The same, building the rim only when the rim's circle could come nearer than the vertices and
// the cut (a clearance search calls this per triangle, and most calls never need it).
DiscTriangleResult distance_disc_triangle(const Disc& disc, const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                          double upper = std::numeric_limits<double>::infinity());

}  // namespace cdecom
