// --method names → methods. Names with a resolution take it after a colon ("fcl-mesh:2000").
#include <cerrno>
#include <cstdlib>
#include <string>

#include "cdecom/error.h"
#include "cdecom/methods/method.h"
#include "exact_method.h"
#include "method_factories.h"
#include "paper_method.h"

namespace cdecom {

namespace {

// "name:N" → (name, N); N must be a positive integer. "name" alone → (name, 0).
std::pair<std::string, int> split_spec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return {spec, 0};
  const std::string name = spec.substr(0, colon), digits = spec.substr(colon + 1);
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(digits.c_str(), &end, 10);
  if (digits.empty() || *end != '\0' || errno == ERANGE || n <= 0 || n > 10'000'000)
    throw InputError("--method '" + spec + "': the resolution after ':' must be a positive integer");
  return {name, static_cast<int>(n)};
}

}  // namespace

std::unique_ptr<Method> make_method(const std::string& spec, CapModel caps) {
  const auto [name, n] = split_spec(spec);
  const bool has_resolution = spec.find(':') != std::string::npos;
  if ((name == "exact" || name == "exact-nobvh" || name == "paper") && has_resolution)
    throw InputError("--method '" + spec + "': " + name + " takes no resolution");
  if (name == "exact") return std::make_unique<ExactMethod>(caps, Traversal::bvh);
  if (name == "exact-nobvh") return std::make_unique<ExactMethod>(caps, Traversal::brute_force);
  if (name == "paper") {
    if (caps != CapModel::flat)
      throw InputError("--method paper: the paper's algorithm models flat caps only (use --caps flat)");
    return std::make_unique<PaperMethod>();
  }
  // Each baseline family answers for its own names (nullptr: not mine).
  for (auto factory : method_factories()) {
    if (std::unique_ptr<Method> m = factory(name, n, has_resolution, caps)) return m;
  }
  std::string known = "exact, exact-nobvh, paper";
  for (const std::string& k : baseline_method_names()) known += ", " + k;
  throw InputError("--method '" + spec + "': unknown method (known: " + known + ")");
}

}  // namespace cdecom
