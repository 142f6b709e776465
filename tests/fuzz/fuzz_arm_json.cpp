// The arm description (JSON): parses or raises InputError; a parsed arm has finite radii > 0.
#include <cmath>

#include "cdecom/io/arm_description.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const cdecom::ArmDescription arm =
        cdecom::parse_arm_description(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (arm.sections.empty()) cdecom::fuzz::broken("an arm without sections");
    for (const auto& s : arm.sections)
      if (!std::isfinite(s.radius) || !(s.radius > 0)) cdecom::fuzz::broken("a radius that is not finite and > 0");
  } catch (const cdecom::InputError&) {
  }
  return 0;
}
