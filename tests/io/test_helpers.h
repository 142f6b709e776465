#pragma once
// Small helpers for the I/O tests: scratch files and expecting an InputError with a message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cdecom/error.h"

namespace cdecom::testing {

// A scratch folder per test process, removed at exit. CTest runs a binary's tests as separate
// processes side by side (-j), so the folder is keyed by the process id: a folder per binary
// let two tests' run_command() outputs (cmd.out, cmd.err) overwrite each other.
inline std::filesystem::path scratch_dir() {
  struct Folder {
    std::filesystem::path path;
    Folder()
        : path(std::filesystem::temp_directory_path() /
               ("cdecom-test-" + std::to_string(::getpid()) + "-" +
                std::to_string(std::hash<std::string>{}(::testing::UnitTest::GetInstance()->original_working_dir())))) {
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder dir;
  return dir.path;
}

inline std::string write_file(const std::string& name, const std::string& content) {
  const auto path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary) << content;
  return path.string();
}

// Runs f and expects an InputError whose message contains every one of `parts`.
template <class F>
void expect_input_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError containing '" << *parts.begin() << "'";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "message: " << msg << "\nmissing: " << p;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message must be one line: " << msg;
  }
}

inline std::string dataset(const std::string& name) { return std::string(CDECOM_DATASET_CACHE) + "/" + name; }

}  // namespace cdecom::testing
