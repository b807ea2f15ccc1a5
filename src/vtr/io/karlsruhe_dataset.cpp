#include "vtr/io/karlsruhe_dataset.hpp"

#include <cstdio>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/file_stereo_dataset.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

constexpr double kDefaultRateHz = 10.0;

std::size_t countImages(const fs::path& folder, const std::string& prefix) {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(prefix) && name.ends_with(".png")) ++n;
  }
  return n;
}

fs::path frameFile(const fs::path& folder, const char* prefix, std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%s_%06zu.png", prefix, i);
  return folder / name;
}

camera::StereoRig readRig(const fs::path& file, const fs::path& first_image) {
  const auto calib = readCalibText(file);
  const auto p1 = calibValue(calib, "P1_roi", 12, file);
  const auto p2 = calibValue(calib, "P2_roi", 12, file);
  camera::StereoRig rig{p1[0], p1[5], p1[2], p1[6], -p2[3] / p2[0], 0, 0};
  if (calib.has("roi")) {
    const auto roi = calibValue(calib, "roi", 4, file);
    rig.width = imageSidePx(roi[1] - roi[0] + 1, "calibration key 'roi' width", file);
    rig.height = imageSidePx(roi[3] - roi[2] + 1, "calibration key 'roi' height", file);
  } else {
    const cv::Mat image = readGrayImage(first_image, {});
    rig.width = image.cols;
    rig.height = image.rows;
  }
  checkRig(rig, file.string());
  return rig;
}

/// insdata.txt rows (t_ns lat lon alt x y z ...), one per frame with increasing times, or
/// none when there is no insdata.txt. Throws naming the file and the line otherwise.
std::vector<std::vector<double>> readInsRows(const fs::path& file, std::size_t count) {
  std::vector<std::vector<double>> rows;
  if (!fs::exists(file)) return rows;
  const auto lines = readLines(file, "insdata");
  for (std::size_t i = 0; i < lines.size() && rows.size() < count; ++i) {
    std::vector<double> v;
    if (lines[i].empty() || lines[i][0] == '#') continue;
    if (!parseNumbers(lines[i], &v) || v.size() < 7) {
      throw DatasetError(file.string() + ":" + std::to_string(i + 1) +
                         ": expected 't_ns lat lon alt x y z ...'");
    }
    checkTimestampOrder(v[0] * 1e-9,
                        rows.empty() ? std::nullopt : std::optional(rows.back()[0] * 1e-9), file,
                        i + 1);
    rows.push_back(v);
  }
  if (rows.size() < count)
    throw DatasetError(file.string() + ": has " + std::to_string(rows.size()) + " rows for " +
                       std::to_string(count) + " frames (one row per frame, in order)");
  return rows;
}

std::vector<double> timestampsFrom(const std::vector<std::vector<double>>& rows,
                                   std::size_t count) {
  std::vector<double> times(count);
  for (std::size_t i = 0; i < count; ++i)
    times[i] = rows.empty() ? static_cast<double>(i) / kDefaultRateHz : rows[i][0] * 1e-9;
  return times;
}

}  // namespace

bool looksLikeKarlsruhe(const fs::path& dir) {
  return fs::exists(dir / "calib.txt") && fs::is_directory(dir / "images");
}

std::unique_ptr<StereoDataset> openKarlsruhe(const fs::path& dir) {
  const fs::path images = dir / "images";
  requireDirectory(images, "images");
  DatasetContents c;
  c.layout = "karlsruhe";
  c.root = dir;
  c.name = folderName(dir);
  const std::size_t n_left = countImages(images, "I1_");
  const std::size_t n_right = countImages(images, "I2_");
  if (n_left != n_right) {
    throw DatasetError(images.string() + ": left/right count mismatch: " + std::to_string(n_left) +
                       " I1_*.png, " + std::to_string(n_right) + " I2_*.png");
  }
  c.rig = readRig(dir / "calib.txt", frameFile(images, "I1", 0));
  for (std::size_t i = 0; i < n_left; ++i) {
    c.left_files.push_back(frameFile(images, "I1", i));
    c.right_files.push_back(frameFile(images, "I2", i));
  }
  const auto rows = readInsRows(dir / "insdata.txt", n_left);
  c.timestamps = timestampsFrom(rows, n_left);
  if (!rows.empty()) {
    GroundTruth gt;
    gt.translation_only = true;
    gt.source = "insdata.txt GPS/INS east/north/up (translation only)";
    gt.T_w_c.resize(n_left);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      geometry::Transform T = geometry::Transform::Identity();
      T.translation() = geometry::Vec3(rows[i][4], rows[i][5], rows[i][6]);
      gt.T_w_c[i] = T;
    }
    c.ground_truth = gt;
  }
  return std::make_unique<FileStereoDataset>(std::move(c));
}

}  // namespace vtr::io
