#pragma once
// The one error type for bad input. Its message is a single line naming where the problem is
// (file, row, section or element) and the rule that was broken; programs map it to exit status 2.
#include <stdexcept>
#include <string>

namespace cdecom {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace cdecom
