#include "vtr/io/vtr_dataset.hpp"

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/file_stereo_dataset.hpp"
#include "vtr/io/rig_file.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

std::size_t countPngs(const fs::path& folder) {
  requireDirectory(folder, "image");
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(folder)) n += entry.path().extension() == ".png";
  return n;
}

fs::path frameFile(const fs::path& folder, std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06zu.png", i);
  return folder / name;
}

std::vector<double> readTimes(const fs::path& file) {
  requireFile(file, "timestamps");
  std::vector<double> times;
  const auto lines = readLines(file, "timestamps");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<double> v;
    if (lines[i].empty() || lines[i][0] == '#') continue;
    if (!parseNumbers(lines[i], &v) || v.size() != 1) {
      throw DatasetError(file.string() + ":" + std::to_string(i + 1) +
                         ": expected one timestamp in seconds");
    }
    checkTimestampOrder(v[0], times.empty() ? std::nullopt : std::optional(times.back()), file,
                        i + 1);
    times.push_back(v[0]);
  }
  return times;
}

std::optional<GroundTruth> readGroundTruth(const fs::path& dir, std::size_t count,
                                           const std::optional<geometry::Transform>& T_v_c) {
  fs::path file = dir / "groundtruth_camera.tum";
  const bool vehicle = !fs::exists(file);
  if (vehicle) file = dir / "groundtruth_vehicle.tum";
  if (!fs::exists(file) || (vehicle && !T_v_c)) return std::nullopt;
  std::vector<StampedPose> poses;
  try {
    poses = readTrajectory(file, TrajectoryFormat::kTum);
  } catch (const DatasetError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw DatasetError(e.what());
  }
  if (poses.size() != count) {
    throw DatasetError(file.string() + ": has " + std::to_string(poses.size()) + " poses for " +
                       std::to_string(count) + " frames");
  }
  GroundTruth gt;
  gt.source = file.filename().string() + (vehicle ? " via T_v_c" : "");
  for (const StampedPose& p : poses) gt.T_w_c.emplace_back(vehicle ? p.T * *T_v_c : p.T);
  return gt;
}

}  // namespace

bool looksLikeVtrDataset(const fs::path& dir) {
  return fs::exists(dir / "rig.yaml") && fs::exists(dir / "times.txt");
}

namespace {

/// Frame files of the separate left/ and right/ folders or the side-by-side stereo/ folder.
void listFrames(const fs::path& dir, FrameLayout layout, DatasetContents* c) {
  if (layout == FrameLayout::kSideBySide) {
    countPngs(dir / "stereo");
    checkTimestampCount(c->timestamps.size(), frameFile(dir / "stereo", c->timestamps.size()),
                        dir / "times.txt");
    for (std::size_t i = 0; i < c->timestamps.size(); ++i) {
      c->left_files.push_back(frameFile(dir / "stereo", i));
      c->right_files.push_back(c->left_files.back());
    }
    c->side_by_side = true;
    return;
  }
  const std::size_t n_left = countPngs(dir / "left");
  const std::size_t n_right = countPngs(dir / "right");
  if (n_left != n_right) {
    throw DatasetError(dir.string() + ": left/right count mismatch: " + std::to_string(n_left) +
                       " left/*.png, " + std::to_string(n_right) + " right/*.png");
  }
  for (const char* side : {"left", "right"})
    checkTimestampCount(c->timestamps.size(), frameFile(dir / side, c->timestamps.size()),
                        dir / "times.txt");
  for (std::size_t i = 0; i < c->timestamps.size(); ++i) {
    c->left_files.push_back(frameFile(dir / "left", i));
    c->right_files.push_back(frameFile(dir / "right", i));
  }
}

}  // namespace

std::unique_ptr<StereoDataset> openVtrDataset(const fs::path& dir) {
  requireDirectory(dir, "dataset");
  DatasetContents c;
  c.layout = "vtr";
  c.root = dir;
  c.name = folderName(dir);
  const RigFile rig_file = readRigFile(dir / "rig.yaml");
  c.rig = rig_file.rig;
  c.T_v_c = rig_file.T_v_c;
  if (rig_file.raw) c.rectify = camera::rectifyMaps(*rig_file.raw, rig_file.rig);
  c.timestamps = readTimes(dir / "times.txt");
  listFrames(dir, rig_file.frames, &c);
  c.ground_truth = readGroundTruth(dir, c.timestamps.size(), c.T_v_c);
  return std::make_unique<FileStereoDataset>(std::move(c));
}

VtrDatasetWriter::VtrDatasetWriter(fs::path dir, const camera::StereoRig& rig,
                                   const std::optional<geometry::Transform>& T_v_c)
    : VtrDatasetWriter(std::move(dir), RigFile(rig, T_v_c)) {}

VtrDatasetWriter::VtrDatasetWriter(fs::path dir, RigFile rig_file)
    : dir_(std::move(dir)), rig_file_(std::move(rig_file)) {
  if (rig_file_.frames == FrameLayout::kSideBySide) {
    fs::create_directories(dir_ / "stereo");
  } else {
    fs::create_directories(dir_ / "left");
    fs::create_directories(dir_ / "right");
  }
  writeRigFile(dir_ / "rig.yaml", rig_file_);
}

void VtrDatasetWriter::add(const cv::Mat& left, const cv::Mat& right, double timestamp,
                           const std::optional<geometry::Transform>& T_w_c,
                           const std::optional<geometry::Transform>& T_w_v) {
  const cv::Size size = rig_file_.storedImageSize();
  if (left.type() != CV_8UC1 || right.type() != CV_8UC1 || left.size() != size ||
      right.size() != size) {
    throw DatasetError(dir_.string() + ": frame " + std::to_string(times_.size()) +
                       ": images must be CV_8UC1 of " + std::to_string(size.width) + "x" +
                       std::to_string(size.height) + (rig_file_.raw ? " (raw size)" : ""));
  }
  const std::size_t i = times_.size();
  bool written = false;
  fs::path file;
  if (rig_file_.frames == FrameLayout::kSideBySide) {
    cv::Mat both;
    cv::hconcat(left, right, both);
    file = frameFile(dir_ / "stereo", i);
    written = cv::imwrite(file.string(), both);
  } else {
    file = frameFile(dir_ / "left", i);
    written = cv::imwrite(file.string(), left) &&
              cv::imwrite(frameFile(dir_ / "right", i).string(), right);
  }
  if (!written) throw DatasetError(file.string() + ": cannot write image");
  times_.push_back(timestamp);
  if (T_w_c) camera_gt_.push_back({timestamp, *T_w_c});
  if (T_w_v) vehicle_gt_.push_back({timestamp, *T_w_v});
}

void VtrDatasetWriter::finish() {
  std::ofstream out(dir_ / "times.txt");
  out.precision(17);
  for (double t : times_) out << t << "\n";
  if (!out) throw DatasetError((dir_ / "times.txt").string() + ": write failed");
  if (camera_gt_.size() == times_.size() && !times_.empty()) {
    writeTrajectory(dir_ / "groundtruth_camera.tum", camera_gt_, TrajectoryFormat::kTum);
  }
  if (vehicle_gt_.size() == times_.size() && !times_.empty()) {
    writeTrajectory(dir_ / "groundtruth_vehicle.tum", vehicle_gt_, TrajectoryFormat::kTum);
  }
}

}  // namespace vtr::io
