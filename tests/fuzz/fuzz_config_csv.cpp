// The configuration table (CSV) for the stored three-section arm, both cap models: parses or raises
// InputError; every parsed row is a valid arm for its cap model.
#include "cdecom/arm.h"
#include "cdecom/io/configuration_table.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cdecom::ArmDescription arm;
  for (double r : {0.045, 0.035, 0.025}) arm.sections.push_back({r, {}, {}, {}});
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const cdecom::CapModel caps : {cdecom::CapModel::flat, cdecom::CapModel::round}) {
    try {
      for (const auto& row : cdecom::parse_configuration_table(text, "fuzz.csv", arm, caps)) {
        cdecom::Arm a;
        a.sections = row.sections;
        try {
          cdecom::validate_arm(a, caps);
        } catch (const cdecom::InputError&) {
          cdecom::fuzz::broken("a parsed row that is not a valid arm");
        }
      }
    } catch (const cdecom::InputError&) {
    }
  }
  return 0;
}
