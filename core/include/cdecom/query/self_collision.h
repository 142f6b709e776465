#pragma once
// Self-collision between the arm's sections (motion-and-planning.md §4; README "Self-collision").
//
// The rule (touching counts, ε = 1e-12·L with L = the arm's scale, as everywhere):
// - sections i and j ≥ i + 2: their solids must not meet;
// - adjacent sections i, i+1, round caps: a pair of backbone points counts unless both lie within
//   arc length e = 2(w_i + w_{i+1}) of the joint (joint_exclusion_length). With e = w_i + w_{i+1}
//   two collinear straight sections would touch by construction (the point at e before the joint
//   is exactly w_i + w_{i+1} from the joint point), hence the factor 2;
// - adjacent sections, flat caps: the parts of the two sections within a bend of π of the joint
//   are exempt against each other: a torus segment bent by ≤ π lies on the closed forward side of
//   its start plane (and behind its end plane), so these parts meet only in the joint plane. For
//   bends ≤ π that is the whole pair (never a self-collision, exactly); beyond π the overhanging
//   part counts against the whole other section.
// A single section never collides with itself here (a section bent past 2π overlaps itself; not
// covered).
//
// Exactness: round caps are exact (tube distance = backbone distance − w_i − w_j, sub-arc pairs
// by distance_subarc_subarc). Flat caps are computed on the round-capped solids of the counted
// pieces, which contain the flat ones: a separation > ε is exact (flat free); when the common
// normal of the closest backbone pair is perpendicular to both tangents (always so at interior
// points, also at parallel ends), the discs there hold the tube-surface points and the value is
// the exact flat distance too (and a collision then is one). Otherwise (the closest pair at a cap,
// not perpendicular) `exact` is false: the distance is a lower bound and a collision verdict the
// conservative answer.
#include <cstdint>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/query/arm_mesh.h"

namespace cdecom {

struct SelfDistance {
  bool collision = false;
  double distance = 0;         // least separation over counted pairs; 0 when colliding; +inf if none
  double clearance = 0;        // signed: backbone distance − w_a − w_b of that pair (< 0: overlap;
                               // round-capped pieces, so for flat caps a lower bound); +inf if none
  int section_a = -1, section_b = -1;  // the pair attaining it (0-based, a < b)
  Vec3 on_a = Vec3::Zero();    // closest pair on the solids; when colliding one common point
  Vec3 on_b = Vec3::Zero();
  bool exact = true;           // see the header comment (false only with flat caps)
};

// e = 2(w_i + w_{i+1}): the round-cap joint neighbourhood of the rule above.
double joint_exclusion_length(double w_i, double w_next);

// The rule as arc-length ranges: which parts of sections i < j count against each other. At most
// two pairs: part a[k] of section i (arc length from its start) against part b[k] of section j.
// Non-adjacent: the whole of both. Adjacent: the far part of i against all of j, and the near part
// of i against the far part of j (n = 0 when both sections lie wholly in the exempt neighbourhood).
// The core's search and the baselines' self versions apply this one function.
struct SelfCountedParts {
  struct Range {
    double lo = 0, hi = 0;
  };
  int n = 0;
  Range a[2], b[2];
};
SelfCountedParts self_counted_parts(const Section& si, const Section& sj, bool adjacent, CapModel caps);

// ε = 1e-12 · arm.scale (exact-algorithm.md §4.3 with the arm alone as the scene).
double self_contact_tolerance(const PreparedArm& arm);

bool self_collide(const PreparedArm& arm);
SelfDistance self_distance(const PreparedArm& arm);
// The same for one section pair a < b only (a = −1: all pairs), e.g. for per-pair statistics.
SelfDistance self_distance_pair(const PreparedArm& arm, int a, int b);
bool self_collide(const Arm& arm, CapModel caps);
SelfDistance self_distance(const Arm& arm, CapModel caps);

// Over all cores (threads = 0: hardware_concurrency), same contract as collide_batch.
std::vector<std::uint8_t> self_collide_batch(const std::vector<Arm>& arms, CapModel caps, unsigned threads = 0);
std::vector<SelfDistance> self_distance_batch(const std::vector<Arm>& arms, CapModel caps, unsigned threads = 0);

}  // namespace cdecom
