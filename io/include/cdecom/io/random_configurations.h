#pragma once
// Seeded, reproducible random configurations within an arm description's ranges: kappa uniform in
// [−curvature_max, curvature_max], s uniform in [length_min, length_max], phi uniform in [−π, π).
// The generator is spelled out (mt19937_64 and 53-bit mantissas), so a seed gives the same set
// on every standard library.
#include <cstdint>
#include <random>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"

namespace cdecom {

// The same sequence one configuration at a time, for searches that stop at an unknown count
// (thin motions): the first n of next() equal random_configurations(arm, n, seed).
class RandomConfigurationStream {
 public:
  // Throws InputError if a section has no ranges.
  RandomConfigurationStream(const ArmDescription& arm, std::uint64_t seed);
  Arm next();

 private:
  const ArmDescription* desc_;
  std::mt19937_64 rng_;
};

// Throws InputError if a section has no ranges.
std::vector<Arm> random_configurations(const ArmDescription& arm, std::size_t count, std::uint64_t seed);

}  // namespace cdecom
