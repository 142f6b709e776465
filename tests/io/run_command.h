#pragma once
// Runs a shell command and captures stdout, stderr and the exit status (for CLI tests).
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "test_helpers.h"

namespace cdecom::testing {

struct CommandResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline CommandResult run_command(const std::string& cmd) {
  const std::string out = (scratch_dir() / "cmd.out").string(), err = (scratch_dir() / "cmd.err").string();
  const int raw = std::system((cmd + " >" + out + " 2>" + err + " </dev/null").c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline std::string cdecom_bin() { return std::string(CDECOM_BIN_DIR) + "/cdecom"; }

}  // namespace cdecom::testing
