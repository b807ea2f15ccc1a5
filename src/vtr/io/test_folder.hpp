#pragma once
// Test helper: a fresh folder under the system temp directory, removed with
// the object, and a few writers for files the reader tests corrupt.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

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

/// A KITTI raw recording in `dir` made of frames `frames` of the shared drive 0001,
/// renumbered from 0, with their timestamps and oxts fixes: a second "drive" of the route.
/// Images and oxts records are symbolic links to the shared data (read in place).
inline void writeKittiSubset(const std::filesystem::path& dir,
                             const std::vector<std::size_t>& frames) {
  namespace fs = std::filesystem;
  const fs::path kitti = sharedData("kitti-raw-2011_09_26_drive_0001");
  for (const char* f : {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"})
    fs::copy_file(kitti / f, dir / f);
  const fs::path from = kitti / "2011_09_26_drive_0001_sync";
  const fs::path to = dir / "2011_09_26_drive_0001_sync";
  for (const char* part : {"image_00", "image_01", "oxts"}) {
    const char* ext = std::string(part) == "oxts" ? "txt" : "png";
    fs::create_directories(to / part / "data");
    std::vector<std::string> stamps;
    std::ifstream in(from / part / "timestamps.txt");
    for (std::string line; std::getline(in, line);) stamps.push_back(line);
    std::ofstream out(to / part / "timestamps.txt");
    char name[32], source[32];
    for (std::size_t k = 0; k < frames.size(); ++k) {
      std::snprintf(name, sizeof name, "%010zu.%s", k, ext);
      std::snprintf(source, sizeof source, "%010zu.%s", frames[k], ext);
      fs::create_symlink(from / part / "data" / source, to / part / "data" / name);
      out << stamps.at(frames[k]) << "\n";
    }
  }
}

}  // namespace vtr::io::testing
