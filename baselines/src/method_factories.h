#pragma once
// How baseline families plug into make_method without touching each other: each family defines
// one factory (in its own .cpp) and lists it in method_factories.cpp.
#include <memory>
#include <string>
#include <vector>

#include "cdecom/methods/method.h"

namespace cdecom {

// A --method name taken apart: "family[:N[:option]...]", e.g. "fcl-mesh:8000:aabb:refit".
struct MethodSpec {
  std::string text;                  // as given, for messages
  std::string family;                // before the first colon
  int resolution = 0;                // N (0 when absent)
  bool has_resolution = false;
  std::vector<std::string> options;  // after N, in order
};

// Throws InputError when N is not a positive integer or an option is empty.
MethodSpec parse_method_spec(const std::string& text);

// Returns a method for the spec, nullptr if the family is not this factory's. Throws InputError
// for a known family with a bad resolution or option.
using MethodFactory = std::unique_ptr<Method> (*)(const MethodSpec& spec, CapModel caps);

std::vector<MethodFactory> method_factories();

// The resolution rule every baseline family shares: `name:N` with N ≥ minimum. `unit` names what N
// counts ("triangles", "points", "capsules"); `example` is a typical N for the message. Throws
// InputError naming the spec and the rule.
void require_resolution(const MethodSpec& spec, int minimum, const std::string& unit, int example);

// The options after N, each taken from one of `groups` (e.g. {{"rebuild", "refit"}}): returns the
// chosen value of each group, its first entry when the spec names none. Throws InputError for an
// option of no group or two of one group, listing what the family takes.
std::vector<std::string> choose_options(const MethodSpec& spec, const std::vector<std::vector<std::string>>& groups);

std::vector<std::string> baseline_method_names();  // for the "known methods" message, e.g. "fcl-mesh:N"

}  // namespace cdecom
