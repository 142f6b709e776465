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
  RandomConfigurationStream starts(arm, seed);  // drawn lazily: a large budget costs no memory
  for (std::size_t c = 0; c < candidates && out.size() < count; ++c) {
    const Arm q0 = starts.next();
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
  auto scaled = [](const Arm& q, double t) {
    Arm r = q;
    for (Section& sec : r.sections) sec.s *= t;
    return r;
  };
  for (const auto& [q0, q1] : thin) {
    if (out.size() + 2 > count) break;
    // The family t ↦ (q0, q1) with every section length × t keeps the motion's shape; short arms
    // (t = 0.05) clear the object, t = 1 collides. Bisection in t until the lengths differ by less
    // than band between the two kept motions (finer makes the certified checks near contact costly).
    Motion free{scaled(q0, 0.05), scaled(q1, 0.05)}, hit{q0, q1};
    if (check_motion(free.first, free.second, caps, object).collision) continue;
    double lo = 0.05, hi = 1, length = 0;
    for (std::size_t i = 0; i < q0.sections.size(); ++i) length += std::max(q0.sections[i].s, q1.sections[i].s);
    bool ok = true;
    while ((hi - lo) * length > band && ok) {  // lengths change by < band across the bracket
      const double mid = 0.5 * (lo + hi);
      const Motion m{scaled(q0, mid), scaled(q1, mid)};
      const MotionCheckResult r = check_motion(m.first, m.second, caps, object);
      if (r.exhausted) ok = false;  // undecided within the budget: drop the candidate
      else if (r.collision) hi = mid, hit = m;
      else lo = mid, free = m;
    }
    // Keep the contact inside the motion: a colliding end state would be found by any discrete check.
    if (!ok || collide(hit.first, caps, object) || collide(hit.second, caps, object)) continue;
    out.push_back(free);
    out.push_back(hit);
  }
  return out;
}

}  // namespace cdecom
