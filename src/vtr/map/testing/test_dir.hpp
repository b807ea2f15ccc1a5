#pragma once
// Test helpers shared by the map store's tests: a fresh per-test folder that is removed
// afterwards, and the message of the MapStoreError a call throws.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "vtr/map/map_store.hpp"

namespace vtr::map::testing {

// A folder under the system temp folder, named by prefix, process and current test, created
// empty on construction and removed with everything in it on destruction.
class TestDir {
 public:
  explicit TestDir(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() /
              (prefix + "_" + std::to_string(::getpid()) + "_" + currentTestName())) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TestDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static std::string currentTestName() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info != nullptr ? info->name() : "no_test";
  }

  std::filesystem::path path_;
};

// What f throws as a MapStoreError ("" when it throws nothing).
template <typename F>
std::string storeErrorOf(F&& f) {
  try {
    f();
  } catch (const MapStoreError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vtr::map::testing
