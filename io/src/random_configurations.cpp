#include "cdecom/io/random_configurations.h"

#include <cmath>
#include <string>

#include "cdecom/error.h"

namespace cdecom {

RandomConfigurationStream::RandomConfigurationStream(const ArmDescription& desc, std::uint64_t seed)
    : desc_(&desc), rng_(seed) {
  for (std::size_t i = 0; i < desc.sections.size(); ++i) {
    const SectionShape& s = desc.sections[i];
    if (!s.length_min || !s.curvature_max)
      throw InputError("sections[" + std::to_string(i) +
                       "]: random configurations need length_min, length_max and curvature_max");
  }
}

Arm RandomConfigurationStream::next() {
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1p-53; };
  const double pi = std::acos(-1.0);
  Arm arm;
  for (const SectionShape& s : desc_->sections) {
    Section sec;
    sec.kappa = uniform(-*s.curvature_max, *s.curvature_max);
    sec.s = uniform(*s.length_min, *s.length_max);
    sec.phi = uniform(-pi, pi);
    sec.w = s.radius;
    arm.sections.push_back(sec);
  }
  return arm;
}

std::vector<Arm> random_configurations(const ArmDescription& desc, std::size_t count, std::uint64_t seed) {
  RandomConfigurationStream stream(desc, seed);
  std::vector<Arm> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(stream.next());
  return out;
}

}  // namespace cdecom
