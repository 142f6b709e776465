#include "method_factories.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "cdecom/error.h"
#include "fcl_capsules_method.h"
#include "fcl_mesh_method.h"
#include "fcl_octree_method.h"
#include "bullet_gimpact_method.h"
#include "ode_opcode_method.h"
#include "cgal_points_method.h"

namespace cdecom {

// Baseline families add their factory here (one line each) as they land.
std::vector<MethodFactory> method_factories() {
  return {make_fcl_mesh_method, make_fcl_capsules_method, make_fcl_octree_method, make_bullet_gimpact_method, make_ode_opcode_method,
          make_cgal_points_method};
}

std::vector<std::string> baseline_method_names() {
  return {"fcl-mesh:N[:aabb|obbrss|rss|kios][:rebuild|refit]", "fcl-capsules:K", "fcl-octree:R[:K]", "bullet-gimpact:N[:rebuild|refit]",
          "ode-opcode:N[:rebuild|refit]", "cgal-points:N"};
}

MethodSpec parse_method_spec(const std::string& text) {
  MethodSpec spec;
  spec.text = text;
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  spec.family = parts[0];
  if (parts.size() == 1) return spec;
  const std::string& digits = parts[1];
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(digits.c_str(), &end, 10);
  if (digits.empty() || *end != '\0' || errno == ERANGE || n <= 0 || n > 10'000'000)
    throw InputError("--method '" + text + "': the resolution after ':' must be a positive integer");
  spec.resolution = static_cast<int>(n);
  spec.has_resolution = true;
  for (std::size_t i = 2; i < parts.size(); ++i) {
    if (parts[i].empty()) throw InputError("--method '" + text + "': empty option after ':'");
    spec.options.push_back(parts[i]);
  }
  return spec;
}

void require_resolution(const MethodSpec& spec, int minimum, const std::string& unit, int example) {
  const std::string& name = spec.family;
  if (!spec.has_resolution)
    throw InputError("--method '" + name + "': give the " + unit + " per section after a colon, e.g. " + name + ":" +
                     std::to_string(example));
  if (spec.resolution < minimum)
    throw InputError("--method '" + name + ":" + std::to_string(spec.resolution) + "': needs at least " +
                     std::to_string(minimum) + " " + unit + " per section");
}

std::vector<std::string> choose_options(const MethodSpec& spec, const std::vector<std::vector<std::string>>& groups) {
  std::vector<std::string> chosen(groups.size());
  std::string takes;
  for (const auto& g : groups) {
    std::string alternatives;
    for (const std::string& o : g) alternatives += (alternatives.empty() ? "" : "|") + o;
    takes += ":" + alternatives;
  }
  for (const std::string& option : spec.options) {
    std::size_t group = groups.size();
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (std::find(groups[g].begin(), groups[g].end(), option) != groups[g].end()) group = g;
    if (group == groups.size())
      throw InputError("--method '" + spec.text + "': unknown option '" + option + "' (" + spec.family + ":N takes " +
                       (takes.empty() ? std::string("no options") : "[" + takes + "]") + ")");
    if (!chosen[group].empty())
      throw InputError("--method '" + spec.text + "': options '" + chosen[group] + "' and '" + option +
                       "' exclude each other");
    chosen[group] = option;
  }
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (chosen[g].empty()) chosen[g] = groups[g].front();
  return chosen;
}

}  // namespace cdecom
