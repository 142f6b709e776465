#pragma once
// Shared by the libFuzzer targets: bad input must end in InputError (exit status 2 in the
// programs); anything else — another exception, a crash, a sanitizer report — is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "cdecom/error.h"

namespace cdecom::fuzz {

// A scratch file per process for the readers that take a path (load_mesh, load_scene), in
// /dev/shm when there is one: a file on a busy disk costs milliseconds, in memory 0.1 ms.
inline std::string scratch_path(const std::string& name) {
  static const std::string dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return dir + "/cdecom-fuzz-" + std::to_string(::getpid()) + "-" + name;
}

inline std::string write_scratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  return path;
}

// An invariant broken: print it and abort, which libFuzzer records as a crash with the input.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "cdecom fuzz: invariant broken: %s\n", what);
  std::abort();
}

}  // namespace cdecom::fuzz
