#include "cdecom/io/arm_description.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cdecom/error.h"

namespace cdecom {

namespace {

using nlohmann::json;

double positive_number(const json& j, const std::string& where, const std::string& source, bool allow_zero) {
  if (!j.is_number()) throw InputError(source + ": " + where + ": must be a number (got " + j.dump() + ")");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
    throw InputError(source + ": " + where + ": must be a finite number " + (allow_zero ? ">= 0" : "> 0") +
                     " (got " + j.dump() + ")");
  return v;
}

}  // namespace

ArmDescription parse_arm_description(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and numbers that overflow a double
    throw InputError(source + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw InputError(source + ": top level must be an object with a \"sections\" array");
  for (const auto& [key, value] : doc.items())
    if (key != "sections" && key != "name" && key != "description")
      throw InputError(source + ": unknown key \"" + key + "\" (allowed: sections, name, description)");
  if (!doc.contains("sections") || !doc["sections"].is_array() || doc["sections"].empty())
    throw InputError(source + ": \"sections\" must be a non-empty array of {\"radius\": ...} objects");

  ArmDescription arm;
  if (doc.contains("name")) {
    if (!doc["name"].is_string()) throw InputError(source + ": name: must be a string");
    arm.name = doc["name"].get<std::string>();
  }
  const json& secs = doc["sections"];
  for (std::size_t i = 0; i < secs.size(); ++i) {
    const std::string at = "sections[" + std::to_string(i) + "]";
    const json& s = secs[i];
    if (!s.is_object()) throw InputError(source + ": " + at + ": must be an object like {\"radius\": 0.045}");
    for (const auto& [key, value] : s.items())
      if (key != "radius" && key != "length_min" && key != "length_max" && key != "curvature_max")
        throw InputError(source + ": " + at + ": unknown key \"" + key +
                         "\" (allowed: radius, length_min, length_max, curvature_max)");
    if (!s.contains("radius")) throw InputError(source + ": " + at + ": \"radius\" is required");
    SectionShape shape;
    shape.radius = positive_number(s["radius"], at + ".radius", source, false);
    if (s.contains("length_min")) shape.length_min = positive_number(s["length_min"], at + ".length_min", source, false);
    if (s.contains("length_max")) shape.length_max = positive_number(s["length_max"], at + ".length_max", source, false);
    if (s.contains("curvature_max"))
      shape.curvature_max = positive_number(s["curvature_max"], at + ".curvature_max", source, true);
    if (shape.length_min.has_value() != shape.length_max.has_value())
      throw InputError(source + ": " + at + ": give both length_min and length_max, or neither");
    if (shape.length_min && *shape.length_min > *shape.length_max)
      throw InputError(source + ": " + at + ": length_min must be <= length_max");
    arm.sections.push_back(shape);
  }
  return arm;
}

ArmDescription load_arm_description(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be opened for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": file is empty");
  return parse_arm_description(ss.str(), path);
}

}  // namespace cdecom
