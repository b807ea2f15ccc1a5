#pragma once
// Test helper: the shared EuRoC V1_01 micro sequence as a vtr-layout recording
// of raw images (symlinks to the EuRoC files) with a raw rig file, optionally
// with the right camera's mount turned by a small rotation (a miscalibration).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "vtr/io/euroc_calibration.hpp"
#include "vtr/io/rig_file.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::calibration::testing {

inline std::filesystem::path eurocMicro() {
  return std::filesystem::path(VTR_SHARED_DATA_DIR) / "euroc-V1_01_easy-micro";
}

/// Writes rig.yaml, times.txt and left/, right/ links into `dir`.
inline void writeEurocAsRaw(const std::filesystem::path& dir,
                            const geometry::Mat3& C_error = geometry::Mat3::Identity()) {
  namespace fs = std::filesystem;
  const fs::path mav = eurocMicro() / "mav0";
  io::AslCamera right = io::readAslCamera(mav / "cam1/sensor.yaml");
  right.T_b_c.linear() = right.T_b_c.linear() * C_error;
  const io::StereoRectification rect =
      io::rectifyStereo(io::readAslCamera(mav / "cam0/sensor.yaml"), right, "euroc");
  io::RigFile rig_file(rect.rig);
  rig_file.raw = rect.raw;
  io::writeRigFile(dir / "rig.yaml", rig_file);
  fs::create_directories(dir / "left");
  fs::create_directories(dir / "right");
  // cam0/data.csv lists the frames; cam1 has the same file names.
  std::ifstream list(mav / "cam0/data.csv");
  std::string line, times;
  for (std::size_t i = 0; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::string file = line.substr(line.find(',') + 1);
    char name[32];
    std::snprintf(name, sizeof(name), "%06zu.png", i++);
    fs::create_symlink(mav / "cam0/data" / file, dir / "left" / name);
    fs::create_symlink(mav / "cam1/data" / file, dir / "right" / name);
    times += line.substr(0, line.find(',')) + "e-9\n";
  }
  io::testing::writeText(dir / "times.txt", times);
}

}  // namespace vtr::calibration::testing
