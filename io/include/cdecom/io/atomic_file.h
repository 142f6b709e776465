#pragma once
// Results are written atomically: to a temporary file beside the target, then renamed, so an
// interrupted run never leaves a half-written table.
#include <string>

namespace cdecom {

// Throws std::runtime_error if the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace cdecom
