// Point against the exact solids (design note §2). Flat caps are evaluated per sub-arc as
// min_j dist(p, S^F_j), which equals the note's "in some W_j, else nearer end disc" rule and stays
// exact when wedges overlap (|Θ| > 2π).
#include "cdecom/distance/point_solid.h"

#include <algorithm>
#include <limits>

#include "cdecom/distance/point_subarc.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom {

Disc start_disc(const SubArc& first) { return {first.B0, first.t0, first.w}; }
Disc end_disc(const SubArc& last) { return {last.B2, last.t1, last.w}; }

bool in_wedge(const Vec3& p, const SubArc& arc, double eps) {
  return (p - arc.B0).dot(arc.t0) >= -eps && (arc.B2 - p).dot(arc.t1) >= -eps;
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance to the backbone of the whole section, and whether p is in the flat solid.
struct SectionScan {
  double d_gamma = kInf;  // min_j d_Γj
  double flat_out = kInf;  // min_j dist(p, S^F_j) (flat only)
  bool flat_in = false;
};

SectionScan scan(const Vec3& p, const SubArc* arcs, int count, bool flat) {
  SectionScan s;
  for (int j = 0; j < count; ++j) {
    const SubArc& a = arcs[j];
    const double d = distance_point_subarc(p, a).distance;
    s.d_gamma = std::min(s.d_gamma, d);
    if (!flat) continue;
    if (in_wedge(p, a)) {
      // Inside W_j the nearest point of S^F_j is in p's own meridian (§2, proof of (I1)).
      if (d <= a.w) s.flat_in = true;
      s.flat_out = std::min(s.flat_out, std::max(0.0, d - a.w));
    } else {
      // Outside W_j the nearest point of S^F_j lies on one of its end discs (§2).
      s.flat_out = std::min({s.flat_out, distance_point_disc(p, start_disc(a)),
                             distance_point_disc(p, end_disc(a))});
    }
  }
  return s;
}
}  // namespace

double signed_distance_point_section(const Vec3& p, const SubArc* arcs, int count, CapModel caps) {
  const bool flat = caps == CapModel::flat;
  const SectionScan s = scan(p, arcs, count, flat);
  const double w = arcs[0].w;
  if (!flat) return s.d_gamma - w;
  if (!s.flat_in) return s.flat_out;
  // Exact depth inside the flat solid: nearest of the tube wall and the two end discs (§2).
  const double depth = std::min({w - s.d_gamma, distance_point_disc(p, start_disc(arcs[0])),
                                 distance_point_disc(p, end_disc(arcs[count - 1]))});
  return -depth;
}

bool point_in_section(const Vec3& p, const SubArc* arcs, int count, CapModel caps) {
  const bool flat = caps == CapModel::flat;
  const SectionScan s = scan(p, arcs, count, flat);
  return flat ? s.flat_in : s.d_gamma <= arcs[0].w;
}

PointArmResult signed_distance_point_arm(const Vec3& p, const std::vector<SubArc>& arcs, CapModel caps) {
  PointArmResult r;
  r.signed_distance = kInf;
  for (std::size_t b = 0; b < arcs.size();) {
    const int count = arcs[b].count;
    const double d = signed_distance_point_section(p, &arcs[b], count, caps);
    if (d < r.signed_distance) r.signed_distance = d, r.section = arcs[b].section;
    b += static_cast<std::size_t>(count);
  }
  return r;
}

bool point_in_arm(const Vec3& p, const std::vector<SubArc>& arcs, CapModel caps) {
  for (std::size_t b = 0; b < arcs.size();) {
    const int count = arcs[b].count;
    if (point_in_section(p, &arcs[b], count, caps)) return true;
    b += static_cast<std::size_t>(count);
  }
  return false;
}

double distance_point_arm(const Vec3& p, const Arm& arm, CapModel caps) {
  validate_arm(arm, caps);
  const std::vector<SubArc> arcs = make_subarcs(arm, forward_kinematics(arm));
  return std::max(0.0, signed_distance_point_arm(p, arcs, caps).signed_distance);
}

bool point_in_arm(const Vec3& p, const Arm& arm, CapModel caps) {
  validate_arm(arm, caps);
  return point_in_arm(p, make_subarcs(arm, forward_kinematics(arm)), caps);
}

}  // namespace cdecom
