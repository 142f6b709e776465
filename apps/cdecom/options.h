#pragma once
// Small, strict command-line parsing shared by the subcommands: every malformed value is an
// InputError naming the option.
#include <map>
#include <string>
#include <vector>

#include "cdecom/io/mesh_loader.h"

namespace cdecom::cli {

// Parses "--name value" pairs and bare positional arguments. `flags` lists options that take no value.
struct Options {
  std::map<std::string, std::string> values;
  std::vector<std::string> positional;
  bool has(const std::string& name) const { return values.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  std::string require(const std::string& name) const;
};

Options parse_options(int argc, char** argv, int first, const std::vector<std::string>& allowed,
                      const std::vector<std::string>& flags = {});

double parse_double(const std::string& text, const std::string& option);
Vec3 parse_triple(const std::string& text, const std::string& option);

// --scale, --translate, --rotate-rpy (degrees are not accepted: radians, like everything else).
MeshPose parse_pose(const Options& opts);

// A table to --out (written atomically) or, without --out, to stdout.
void write_output(const Options& opts, const std::string& text);

}  // namespace cdecom::cli
