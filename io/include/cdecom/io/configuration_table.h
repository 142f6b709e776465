#pragma once
// Configuration tables (CSV) of the `cdecom check` contract: header kappa1,s1,phi1,kappa2,...;
// one configuration per row, values in metres and radians.
#include <string>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"

namespace cdecom {

struct ConfigurationRow {
  std::size_t line = 0;           // line number in the file (1-based), for messages
  std::vector<Section> sections;  // kappa, s, phi from the row; w from the arm description
};

// The expected header for an arm of n sections.
std::string configuration_header(std::size_t sections);

// Parses and validates every row (finite numbers, s > 0, and the arm's rules for the cap model,
// e.g. |kappa|*w < 1 for flat caps). Throws InputError "SOURCE: line L (config K), column C: rule".
std::vector<ConfigurationRow> parse_configuration_table(const std::string& csv_text, const std::string& source,
                                                        const ArmDescription& arm, CapModel caps);
std::vector<ConfigurationRow> load_configuration_table(const std::string& path, const ArmDescription& arm,
                                                       CapModel caps);

}  // namespace cdecom
