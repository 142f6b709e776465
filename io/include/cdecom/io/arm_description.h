#pragma once
// The arm description file (JSON) of the `cdecom check` contract:
//   {"sections": [{"radius": 0.045, "length_min": 0.2, "length_max": 0.4, "curvature_max": 6}, ...]}
// radius is required; the ranges are optional and used for random sampling.
#include <optional>
#include <string>
#include <vector>

namespace cdecom {

struct SectionShape {
  double radius = 0;
  std::optional<double> length_min, length_max, curvature_max;
};

struct ArmDescription {
  std::string name;
  std::vector<SectionShape> sections;
};

// Throws InputError naming the file, the element (e.g. "sections[2].radius") and the rule.
ArmDescription parse_arm_description(const std::string& json_text, const std::string& source);
ArmDescription load_arm_description(const std::string& path);

}  // namespace cdecom
