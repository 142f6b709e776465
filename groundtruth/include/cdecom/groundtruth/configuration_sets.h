#pragma once
// Configuration sets for validation (architecture.md "Benchmark protocol"): uniformly random ones
// (random_configurations, seeded) and near-contact ones whose certified clearance lies in a thin
// band on either side of contact — half just free, half just colliding.
//
// Near-contact construction: candidate k is random_configurations(arm, 1, seed_k) with seed_k a
// fixed mix of (seed, k). Along the family t ↦ (all section lengths × t), t ∈ [0.05, 1], a candidate
// that the oracle certifies colliding at t = 1 and free at t = 0.05 is bisected (Illinois on the
// oracle's clearance estimate, every step keeping a certified free and a certified colliding end)
// until the oracle certifies the clearance c (§ oracle.h) in the target window:
//   just free:      FREE    and  band/1000 ≤ c ≤ band
//   just colliding: COLLIDE and  −band ≤ c ≤ −band/1000
// with band = band_rel · (smallest section radius). The 1/1000 margin keeps every label clear of
// the §4.3 contact tolerance. Even candidates aim at the free side, odd ones at the colliding
// side; the first count/2 (rounded up) successes of each side are kept, in candidate order, so the
// set does not depend on the thread count. Output order: free ones, then colliding ones.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/io/arm_description.h"

namespace cdecom {

struct ConfigurationSetSpec {
  enum class Kind { random, near } kind = Kind::random;
  std::size_t count = 0;
  double band = 0;  // near: relative to the smallest section radius
  std::string name; // for file names: "random10000", "near2000-1e-3"
};

// "random:N" or "near:N:BAND" (N ≥ 1, 0 < BAND < 1). Throws InputError naming the option.
ConfigurationSetSpec parse_configuration_set(const std::string& text);

struct NearContactStats {
  std::size_t candidates = 0;  // candidates examined
  std::size_t rejected = 0;    // no certified crossing, or the window not reached
};

std::vector<Arm> near_contact_configurations(const Oracle& oracle, const ArmDescription& arm, CapModel caps,
                                             std::size_t count, double band_rel, std::uint64_t seed, int threads,
                                             NearContactStats* stats = nullptr);

// The set a spec names (random: random_configurations(arm, count, seed)).
std::vector<Arm> make_configuration_set(const ConfigurationSetSpec& spec, const Oracle& oracle,
                                        const ArmDescription& arm, CapModel caps, std::uint64_t seed, int threads,
                                        NearContactStats* stats = nullptr);

// Runs f(k) for k in [0, n) on `threads` threads (≥ 1), interleaved by index; f writes results by
// index, so the outcome equals the serial one. Rethrows the first exception.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f);

}  // namespace cdecom
