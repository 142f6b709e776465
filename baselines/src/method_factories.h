#pragma once
// How baseline families plug into make_method without touching each other: each family defines
// one factory (in its own .cpp) and lists it in method_factories.cpp.
#include <memory>
#include <string>
#include <vector>

#include "cdecom/methods/method.h"

namespace cdecom {

// Returns a method for `name` (with resolution `n`, and whether one was given), nullptr if the
// name is not this family's. Throws InputError for a known name with a bad resolution.
using MethodFactory = std::unique_ptr<Method> (*)(const std::string& name, int n, bool has_resolution,
                                                  CapModel caps);

std::vector<MethodFactory> method_factories();

// The resolution rule every baseline family shares: `name:N` with N ≥ minimum. `unit` names what N
// counts ("triangles", "points", "capsules"); `example` is a typical N for the message. Throws
// InputError naming the spec and the rule.
void require_resolution(const std::string& name, int n, bool has_resolution, int minimum, const std::string& unit,
                        int example);
std::vector<std::string> baseline_method_names();  // for the "known methods" message, e.g. "fcl-mesh:N"

}  // namespace cdecom
