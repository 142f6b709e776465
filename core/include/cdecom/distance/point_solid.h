#pragma once
// Membership and distance of a point to the exact arm solid, flat or round caps (design note §2
// "Distances to the solids", "Membership"). A section is given by its sub-arcs, which are
// contiguous in make_subarcs' output; the arm is the union of its sections.
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/distance/point_disc.h"
#include "cdecom/kinematics/subarc.h"

namespace cdecom {

// The end discs D(0) and D(s) of a section from its first and last sub-arc (normals along the
// backbone tangent at each end).
Disc start_disc(const SubArc& first);
Disc end_disc(const SubArc& last);

// True when p lies in the closed wedge W_j of the sub-arc (design note §2): between the plane
// through B0 normal to t0 and the plane through B2 normal to t1. `eps` widens it (≥ 0).
bool in_wedge(const Vec3& p, const SubArc& arc, double eps = 0);

// Signed distance from p to the solid of one section, whose sub-arcs are arcs[0 .. count-1].
// Outside: the exact Euclidean distance (> 0). Inside or on the boundary: minus a depth (≤ 0):
// round caps give w − d_Γ (a lower bound on the true depth), flat caps the exact depth
// min(w − d_Γ, δ_D(D(0)), δ_D(D(s))) (§2). Flat caps need |κ|w < 1 (not checked here).
double signed_distance_point_section(const Vec3& p, const SubArc* arcs, int count, CapModel caps);

// Membership (closed sets): round d_Γ ≤ w; flat ∃j: p ∈ W_j and d_Γj ≤ w.
bool point_in_section(const Vec3& p, const SubArc* arcs, int count, CapModel caps);

struct PointArmResult {
  double signed_distance = 0;  // min over sections: exact outside, minus a depth lower bound inside
  int section = -1;            // the section attaining it
};

// Over all sections of the arm given by its sub-arcs (make_subarcs order).
PointArmResult signed_distance_point_arm(const Vec3& p, const std::vector<SubArc>& arcs, CapModel caps);
bool point_in_arm(const Vec3& p, const std::vector<SubArc>& arcs, CapModel caps);

// Convenience forms that validate the arm (InputError) and run the kinematics.
double distance_point_arm(const Vec3& p, const Arm& arm, CapModel caps);  // max(0, signed)
bool point_in_arm(const Vec3& p, const Arm& arm, CapModel caps);

}  // namespace cdecom
