#pragma once
// Test helper: a fresh folder under the system temp directory, removed with
// the object, and a few writers for files the reader tests corrupt.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace vtr::io::testing {

class TestFolder {
 public:
  explicit TestFolder(const std::string& tag) {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("vtr_io_" + tag + "_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TestFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TestFolder(const TestFolder&) = delete;
  TestFolder& operator=(const TestFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

inline std::string sharedData(const std::string& name) {
  return std::string(VTR_SHARED_DATA_DIR) + "/" + name;
}

}  // namespace vtr::io::testing
