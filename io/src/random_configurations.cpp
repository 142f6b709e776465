#include "cdecom/io/random_configurations.h"

#include <cmath>
#include <random>
#include <string>

#include "cdecom/error.h"

namespace cdecom {

std::vector<Arm> random_configurations(const ArmDescription& desc, std::size_t count, std::uint64_t seed) {
  for (std::size_t i = 0; i < desc.sections.size(); ++i) {
    const SectionShape& s = desc.sections[i];
    if (!s.length_min || !s.curvature_max)
      throw InputError("sections[" + std::to_string(i) +
                       "]: random configurations need length_min, length_max and curvature_max");
  }
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1p-53; };
  const double pi = std::acos(-1.0);
  std::vector<Arm> out(count);
  for (Arm& arm : out) {
    for (const SectionShape& s : desc.sections) {
      Section sec;
      sec.kappa = uniform(-*s.curvature_max, *s.curvature_max);
      sec.s = uniform(*s.length_min, *s.length_max);
      sec.phi = uniform(-pi, pi);
      sec.w = s.radius;
      arm.sections.push_back(sec);
    }
  }
  return out;
}

}  // namespace cdecom
