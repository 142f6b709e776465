#include "cdecom/groundtruth/motion_sets.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "cdecom/io/random_configurations.h"
#include "cdecom/motion/certified_motion.h"
#include "cdecom/motion/motion_bound.h"

namespace cdecom {

namespace {

// The step generator is spelled out (mt19937_64, 53-bit mantissas) like random_configurations.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Arm step(const ArmDescription& desc, const Arm& q0, std::mt19937_64& rng, double fraction) {
  constexpr double kPi = 3.14159265358979323846;
  Arm q1 = q0;
  for (std::size_t i = 0; i < q0.sections.size(); ++i) {
    const SectionShape& sh = desc.sections[i];
    Section& s = q1.sections[i];
    const double kmax = *sh.curvature_max, lmin = *sh.length_min, lmax = *sh.length_max;
    s.kappa = std::clamp(s.kappa + (2 * unit(rng) - 1) * fraction * 2 * kmax, -kmax, kmax);
    s.s = std::clamp(s.s + (2 * unit(rng) - 1) * fraction * (lmax - lmin), lmin, lmax);
    s.phi = s.phi + (2 * unit(rng) - 1) * fraction * 2 * kPi;
  }
  return q1;
}

}  // namespace

std::vector<Motion> random_motions(const ArmDescription& arm, std::size_t count, std::uint64_t seed, double fraction) {
  const std::vector<Arm> starts = random_configurations(arm, count, seed);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<Motion> out;
  for (const Arm& q0 : starts) out.push_back({q0, step(arm, q0, rng, fraction)});
  return out;
}

std::vector<Motion> thin_motions(const ArmDescription& arm, const ExactObject& object, CapModel caps,
                                 std::size_t count, std::uint64_t seed, std::size_t candidates) {
  std::vector<Motion> out;
  std::mt19937_64 rng(seed ^ 0x51ed270b27a3f3d1ULL);
  const std::vector<Arm> starts = random_configurations(arm, candidates, seed);
  for (const Arm& q0 : starts) {
    if (out.size() >= count) break;
    if (collide(q0, caps, object)) continue;
    const Arm q1 = step(arm, q0, rng, 0.2);
    if (collide(q1, caps, object)) continue;
    if (check_motion(q0, q1, caps, object).collision) out.push_back({q0, q1});
  }
  return out;
}

std::vector<Motion> grazing_motions(const ArmDescription& arm, const ExactObject& object, CapModel caps,
                                    std::size_t count, std::uint64_t seed, double band) {
  std::vector<Motion> out;
  const std::vector<Motion> thin = thin_motions(arm, object, caps, 5 * count, seed, 1000 * count + 1000);
  for (const auto& [q0, q1] : thin) {
    if (out.size() + 2 > count) break;
    // A free motion from q0 to a nearby q0' (the first tenth of the thin motion is often free).
    const Arm near = interpolate(q0, q1, 1e-3);
    if (check_motion(q0, near, caps, object).collision) continue;
    // Both motions start at q0; at any τ their states differ by τ·(end_hi − end_lo), which moves the
    // arm by at most M(end_lo, end_hi) (§2). Once that is below `band`, the free motion comes within
    // band of the object and the colliding one penetrates it by less than band.
    double lo = 0, hi = 1;  // end(λ) = near + λ·(q1 − near): free at lo, colliding at hi
    Motion free{q0, near}, hit{q0, q1};
    bool found = false;
    for (int it = 0; it < 80 && !found; ++it) {
      const double mid = 0.5 * (lo + hi);
      const Arm end = interpolate(near, q1, mid);
      const MotionCheckResult r = check_motion(q0, end, caps, object);
      if (r.exhausted) break;  // undecided within the budget: drop the candidate
      if (r.collision) hi = mid, hit = {q0, end};
      else lo = mid, free = {q0, end};
      found = motion_bound(free.second, hit.second) < band;
    }
    // Keep the contact inside the motion: a colliding end state would be found by any discrete check.
    if (!found || collide(hit.second, caps, object)) continue;
    out.push_back(free);
    out.push_back(hit);
  }
  return out;
}

}  // namespace cdecom
