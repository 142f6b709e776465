// --method names → methods. Names with a resolution take it after a colon ("fcl-mesh:2000"),
// then any options ("fcl-mesh:2000:aabb:refit").
#include <string>

#include "cdecom/error.h"
#include "cdecom/methods/method.h"
#include "exact_method.h"
#include "method_factories.h"
#include "paper_method.h"

namespace cdecom {

std::unique_ptr<Method> make_method(const std::string& text, CapModel caps) {
  const MethodSpec spec = parse_method_spec(text);
  const std::string& name = spec.family;
  if ((name == "exact" || name == "exact-nobvh" || name == "paper") && spec.has_resolution)
    throw InputError("--method '" + text + "': " + name + " takes no resolution");
  if (name == "exact") return std::make_unique<ExactMethod>(caps, Traversal::bvh);
  if (name == "exact-nobvh") return std::make_unique<ExactMethod>(caps, Traversal::brute_force);
  if (name == "paper") {
    if (caps != CapModel::flat)
      throw InputError("--method paper: the paper's algorithm models flat caps only (use --caps flat)");
    return std::make_unique<PaperMethod>();
  }
  // Each baseline family answers for its own names (nullptr: not mine).
  for (auto factory : method_factories()) {
    if (std::unique_ptr<Method> m = factory(spec, caps)) return m;
  }
  std::string known = "exact, exact-nobvh, paper";
  for (const std::string& k : baseline_method_names()) known += ", " + k;
  throw InputError("--method '" + text + "': unknown method (known: " + known + ")");
}

}  // namespace cdecom
