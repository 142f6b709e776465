#include "options.h"

#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/io/atomic_file.h"

namespace cdecom::cli {

std::string Options::get(const std::string& name, const std::string& fallback) const {
  const auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

std::string Options::require(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw InputError(name + ": this option is required (see --help)");
  return it->second;
}

Options parse_options(int argc, char** argv, int first, const std::vector<std::string>& allowed,
                      const std::vector<std::string>& flags) {
  Options opts;
  auto listed = [](const std::vector<std::string>& list, const std::string& s) {
    for (const auto& x : list)
      if (x == s) return true;
    return false;
  };
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      opts.positional.push_back(arg);
      continue;
    }
    std::string value;
    const auto eq = arg.find('=');
    bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    if (listed(flags, arg)) {
      if (inline_value) throw InputError(arg + ": takes no value");
      opts.values[arg] = "1";
      continue;
    }
    if (!listed(allowed, arg)) throw InputError(arg + ": unknown option (see --help)");
    if (!inline_value) {
      if (i + 1 >= argc) throw InputError(arg + ": needs a value");
      value = argv[++i];
    }
    if (opts.has(arg)) throw InputError(arg + ": given twice");
    opts.values[arg] = value;
  }
  return opts;
}

double parse_double(const std::string& text, const std::string& option) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0') throw InputError(option + ": not a number ('" + text + "')");
  if (!std::isfinite(v) || errno == ERANGE) throw InputError(option + ": must be finite ('" + text + "')");
  return v;
}

Vec3 parse_triple(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ',')) parts.push_back(p);
  if (parts.size() != 3 || text.back() == ',')
    throw InputError(option + ": expects three comma-separated numbers X,Y,Z (got '" + text + "')");
  return {parse_double(parts[0], option), parse_double(parts[1], option), parse_double(parts[2], option)};
}

MeshPose parse_pose(const Options& opts) {
  MeshPose pose;
  if (opts.has("--scale")) pose.scale = parse_double(opts.get("--scale"), "--scale");
  if (opts.has("--translate")) pose.translation = parse_triple(opts.get("--translate"), "--translate");
  if (opts.has("--rotate-rpy")) pose.rpy = parse_triple(opts.get("--rotate-rpy"), "--rotate-rpy");
  pose.validate();
  return pose;
}

void write_output(const Options& opts, const std::string& text) {
  if (opts.has("--out"))
    write_file_atomically(opts.get("--out"), text);
  else
    std::fputs(text.c_str(), stdout);
}

}  // namespace cdecom::cli
