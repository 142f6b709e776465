#pragma once
// Small helpers for the I/O tests: scratch files and expecting an InputError with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cdecom/error.h"

namespace cdecom::testing {

// A scratch folder per test binary, removed at exit.
inline std::filesystem::path scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("cdecom-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
              std::to_string(std::hash<std::string>{}(::testing::UnitTest::GetInstance()->original_working_dir())));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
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
