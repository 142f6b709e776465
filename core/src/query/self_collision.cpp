// Whole-arm self-collision (motion-and-planning.md §4): the counted pieces of each section pair per
// the rule in self_collision.h, sub-arc pairs culled by their chord spheres and capsules (§4.5 of
// exact-algorithm.md), the rest by the exact sub-arc–sub-arc kernel.
#include "cdecom/query/self_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cdecom/bvh/arm_bounds.h"
#include "cdecom/distance/segment_triangle.h"
#include "cdecom/distance/subarc_subarc.h"
#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "parallel_blocks.h"

namespace cdecom {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.141592653589793238462643383279502884;

using Range = SelfCountedParts::Range;

// Counted piece pairs of sections i < j (at most two), per the rule (self_counted_parts).
int counted_pieces(const PreparedArm& arm, int i, int j, Range ra[2], Range rb[2]) {
  const auto section = [&](int k) {
    const SubArc& a = arm.arcs[arm.sections[k].first_arc];
    Section s;
    s.kappa = a.kappa, s.s = a.len * a.count, s.w = arm.sections[k].w;
    return s;
  };
  const SelfCountedParts parts = self_counted_parts(section(i), section(j), j == i + 1, arm.caps);
  for (int k = 0; k < parts.n; ++k) ra[k] = parts.a[k], rb[k] = parts.b[k];
  return parts.n;
}

// Sub-arc a of the arm restricted to [lo, hi] (section arc length), with the chord sphere and chord
// capsule of the piece: a piece of turning φ lies within (c/2)·tan(φ/4) of its chord c, and
// tan(φ/4) ≤ the whole sub-arc's sagitta over its half-chord. The restricted sub-arc itself is made
// only for the pairs that reach the kernel (piece_arc): most pairs are culled before.
struct Piece {
  int a = -1;
  double lo = 0, hi = 0;
  bool whole = false;
  Sphere sphere;
  Capsule capsule;
  bool valid = false;
};

Piece restrict_arc(const PreparedArm& arm, int a, const Range& r) {
  Piece p;
  const SubArc& arc = arm.arcs[a];
  const double s0 = arc.index * arc.len, s1 = s0 + arc.len;
  p.lo = std::max(s0, r.lo), p.hi = std::min(s1, r.hi);
  if (!(p.hi > p.lo)) return p;
  p.valid = true;
  p.a = a;
  p.whole = p.lo == s0 && p.hi == s1;
  const Capsule whole = subarc_capsule(arc);
  if (p.whole) {
    p.sphere = arm.arc_spheres[a], p.capsule = whole;
    return p;
  }
  const Vec3 e0 = backbone_point(arc.f0, arc.kappa, p.lo - s0), e1 = backbone_point(arc.f0, arc.kappa, p.hi - s0);
  const double half = 0.5 * (e1 - e0).norm(), half_whole = 0.5 * (arc.B2 - arc.B0).norm();
  const double slack = 1e-14 * (e0.cwiseAbs().maxCoeff() + e1.cwiseAbs().maxCoeff() + arc.len);
  p.sphere.centre = 0.5 * (e0 + e1);
  p.sphere.radius = half * (1 + 1e-12) + slack;
  p.capsule.a = e0, p.capsule.b = e1;
  p.capsule.radius = half_whole > 0 ? half * std::min(1.0, whole.radius / half_whole) * (1 + 1e-12) + slack : whole.radius;
  return p;
}

SubArc piece_arc(const PreparedArm& arm, const Piece& p) {
  const SubArc& arc = arm.arcs[p.a];
  if (p.whole) return arc;
  const double s0 = arc.index * arc.len;
  SubArc out = make_subarc(arc.f0 * arc_transform(arc.kappa, p.lo - s0), arc.kappa, p.hi - p.lo, 0);
  out.w = arc.w, out.section = arc.section, out.index = arc.index, out.count = arc.count;
  return out;
}

struct Found {
  double d = kInf;  // tube distance (backbone − w_i − w_j), may be negative
  int sa = -1, sb = -1;
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
  Vec3 ta = Vec3::Zero(), tb = Vec3::Zero();  // backbone tangents there (flat-cap exactness)
};

// Searches every counted sub-arc pair, best-first: all pairs that survive the chord-sphere and
// chord-capsule bounds are collected with their lower bounds, then the kernel runs in increasing
// bound order until the bound exceeds the best found, so most pairs never reach it. stop_below:
// return as soon as a tube distance ≤ it is found; prune_above: skip pairs whose lower bound
// exceeds it (or the best so far). only_a ≥ 0: only the pair (only_a, only_b).
Found search(const PreparedArm& arm, double stop_below, double prune_above, int only_a = -1, int only_b = -1) {
  struct Candidate {
    double lb;
    int a, b;  // into pieces
    int i, j;  // sections
  };
  thread_local std::vector<Piece> pieces;
  thread_local std::vector<Candidate> candidates;
  pieces.clear();
  candidates.clear();
  const int ns = static_cast<int>(arm.sections.size());
  for (int i = 0; i < ns; ++i)
    for (int j = i + 1; j < ns; ++j) {
      if (only_a >= 0 && (i != only_a || j != only_b)) continue;
      Range ra[2], rb[2];
      const int np = counted_pieces(arm, i, j, ra, rb);
      const auto& si = arm.sections[i];
      const auto& sj = arm.sections[j];
      const double W = si.w + sj.w;
      // Section-level cull: the exact backbone boxes inflated by the radii (§4.5).
      if (si.backbone_box.exteriorDistance(sj.backbone_box) - W > prune_above) continue;
      for (int p = 0; p < np; ++p)
        for (int a = si.first_arc; a < si.first_arc + si.arc_count; ++a) {
          const Piece A = restrict_arc(arm, a, ra[p]);
          if (!A.valid) continue;
          const int ia = static_cast<int>(pieces.size());
          bool kept = false;
          for (int b = sj.first_arc; b < sj.first_arc + sj.arc_count; ++b) {
            const Sphere& sb0 = arm.arc_spheres[b];
            if ((A.sphere.centre - sb0.centre).norm() - A.sphere.radius - sb0.radius - W > prune_above) continue;
            const Piece B = restrict_arc(arm, b, rb[p]);
            if (!B.valid) continue;
            double lb = (A.sphere.centre - B.sphere.centre).norm() - A.sphere.radius - B.sphere.radius - W;
            if (lb > prune_above) continue;
            // The chord capsules: tighter than the spheres by about tan(α/2), so fewer pairs
            // reach the kernel before the best found passes their bound.
            lb = std::max(lb, distance_segment_segment(A.capsule.a, A.capsule.b, B.capsule.a, B.capsule.b) -
                                  A.capsule.radius - B.capsule.radius - W);
            if (lb > prune_above) continue;
            if (!kept) pieces.push_back(A), kept = true;
            candidates.push_back({lb, ia, static_cast<int>(pieces.size()), i, j});
            pieces.push_back(B);
          }
        }
    }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& x, const Candidate& y) { return x.lb < y.lb; });
  Found best;
  for (const Candidate& c : candidates) {
    if (c.lb > std::min(best.d, prune_above)) break;
    const Piece& A = pieces[static_cast<std::size_t>(c.a)];
    const Piece& B = pieces[static_cast<std::size_t>(c.b)];
    const SubArc arc_a = piece_arc(arm, A), arc_b = piece_arc(arm, B);
    const SubArcSubArcResult r = distance_subarc_subarc(arc_a, arc_b);
    const double d = r.distance - (arm.sections[c.i].w + arm.sections[c.j].w);
    if (d < best.d) {
      best.d = d, best.sa = c.i, best.sb = c.j, best.pa = r.on_a, best.pb = r.on_b;
      best.ta = backbone_tangent(arc_a.f0, arc_a.kappa, r.sigma_a);
      best.tb = backbone_tangent(arc_b.f0, arc_b.kappa, r.sigma_b);
      if (d <= stop_below) return best;
    }
  }
  return best;
}

}  // namespace

double joint_exclusion_length(double w_i, double w_next) { return 2 * (w_i + w_next); }

SelfCountedParts self_counted_parts(const Section& si, const Section& sj, bool adjacent, CapModel caps) {
  SelfCountedParts p;
  const double len_i = si.s, len_j = sj.s;
  if (!adjacent) {
    p.n = 1, p.a[0] = {0, len_i}, p.b[0] = {0, len_j};
    return p;
  }
  double near_i, near_j;  // exempt lengths next to the joint on each side
  if (caps == CapModel::round) {
    near_i = near_j = joint_exclusion_length(si.w, sj.w);
  } else {
    const double ki = std::abs(si.kappa), kj = std::abs(sj.kappa);
    near_i = ki * len_i <= kPi ? len_i : kPi / ki;
    near_j = kj * len_j <= kPi ? len_j : kPi / kj;
  }
  near_i = std::min(near_i, len_i), near_j = std::min(near_j, len_j);
  if (near_i < len_i) p.a[p.n] = {0, len_i - near_i}, p.b[p.n] = {0, len_j}, ++p.n;            // far part of i
  if (near_j < len_j) p.a[p.n] = {len_i - near_i, len_i}, p.b[p.n] = {near_j, len_j}, ++p.n;  // near i, far j
  return p;
}

double self_contact_tolerance(const PreparedArm& arm) { return 1e-12 * arm.scale; }

bool self_collide(const PreparedArm& arm) {
  const double eps = self_contact_tolerance(arm);
  return search(arm, eps, eps).d <= eps;
}

SelfDistance self_distance(const PreparedArm& arm) { return self_distance_pair(arm, -1, -1); }

SelfDistance self_distance_pair(const PreparedArm& arm, int a, int b) {
  const int ns = static_cast<int>(arm.sections.size());
  if (a >= 0 && !(a < b && b < ns)) throw InputError("self_distance_pair: need 0 <= a < b < sections");
  const double eps = self_contact_tolerance(arm);
  const Found f = search(arm, -kInf, kInf, a, b);
  SelfDistance r;
  if (f.sa < 0) {
    r.distance = r.clearance = kInf;
    return r;
  }
  r.clearance = f.d;
  r.section_a = f.sa, r.section_b = f.sb;
  const double wa = arm.sections[f.sa].w, wb = arm.sections[f.sb].w;
  const Vec3 diff = f.pb - f.pa;
  const double dn = diff.norm();
  const Vec3 u = dn > 0 ? Vec3(diff / dn) : Vec3::Zero();
  r.collision = f.d <= eps;
  // Flat caps: exact when the common normal is perpendicular to both tangents (then the discs at
  // both points hold the tube-surface points), or when the backbones themselves meet.
  constexpr double kPerp = 1e-9;  // a residual cosine c misstates the distance by ≤ w·c²
  r.exact = arm.caps == CapModel::round || dn == 0 ||
            (std::abs(u.dot(f.ta)) <= kPerp && std::abs(u.dot(f.tb)) <= kPerp);
  if (r.collision) {
    // A point within w_a of the one backbone point and within w_b of the other.
    const Vec3 common = f.pa + (dn * wa / (wa + wb)) * u;
    r.distance = 0, r.on_a = r.on_b = common;
  } else {
    r.distance = f.d, r.on_a = f.pa + wa * u, r.on_b = f.pb - wb * u;
  }
  return r;
}

bool self_collide(const Arm& arm, CapModel caps) {
  thread_local PreparedArm prepared;
  prepare_arm(arm, caps, prepared);
  return self_collide(prepared);
}

SelfDistance self_distance(const Arm& arm, CapModel caps) {
  thread_local PreparedArm prepared;
  prepare_arm(arm, caps, prepared);
  return self_distance(prepared);
}

std::vector<std::uint8_t> self_collide_batch(const std::vector<Arm>& arms, CapModel caps, unsigned threads) {
  validate_arms(arms, caps);
  std::vector<std::uint8_t> out(arms.size(), 0);
  detail::parallel_blocks(arms.size(), threads, [&](std::size_t k) { out[k] = self_collide(arms[k], caps); });
  return out;
}

std::vector<SelfDistance> self_distance_batch(const std::vector<Arm>& arms, CapModel caps, unsigned threads) {
  validate_arms(arms, caps);
  std::vector<SelfDistance> out(arms.size());
  detail::parallel_blocks(arms.size(), threads, [&](std::size_t k) { out[k] = self_distance(arms[k], caps); });
  return out;
}

}  // namespace cdecom
