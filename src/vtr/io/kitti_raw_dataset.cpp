#include "vtr/io/kitti_raw_dataset.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/file_stereo_dataset.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;
using geometry::Transform;

struct KittiPaths {
  fs::path sync;   // ..._sync folder (images, oxts)
  fs::path calib;  // folder holding calib_*.txt
};

KittiPaths locate(const fs::path& dir) {
  const auto sync = findKittiSyncFolder(dir);
  if (!sync) throw DatasetError(dir.string() + ": not a KITTI raw recording (no image_00 folder)");
  KittiPaths p{*sync, *sync};
  if (!fs::exists(p.calib / "calib_cam_to_cam.txt")) p.calib = sync->parent_path();
  return p;
}

/// The row-major 3x3 of `key`; throws naming the file and the key unless it is a rotation.
geometry::Mat3 rotationFromCalib(const CalibText& calib, const std::string& key,
                                 const fs::path& file) {
  const auto v = calibValue(calib, key, 9, file);
  geometry::Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = v[static_cast<std::size_t>(r * 3 + c)];
  if ((R.transpose() * R - geometry::Mat3::Identity()).norm() > 1e-3 || R.determinant() < 0.0)
    throw DatasetError(file.string() + ": calibration key '" + key + "' is not a rotation");
  return R;
}

Transform rigidFromCalib(const fs::path& file) {
  const auto calib = readCalibText(file);
  const geometry::Mat3 R = rotationFromCalib(calib, "R", file);
  const auto t = calibValue(calib, "T", 3, file);
  return geometry::makeTransform(R, {t[0], t[1], t[2]});
}

camera::StereoRig readRig(const fs::path& file, Transform* T_rect0_cam0) {
  const auto calib = readCalibText(file);
  const auto p0 = calibValue(calib, "P_rect_00", 12, file);
  const auto p1 = calibValue(calib, "P_rect_01", 12, file);
  const auto size = calibValue(calib, "S_rect_00", 2, file);
  const geometry::Mat3 R_rect0_cam0 = rotationFromCalib(calib, "R_rect_00", file);
  camera::StereoRig rig{p0[0],
                        p0[5],
                        p0[2],
                        p0[6],
                        -p1[3] / p1[0],
                        imageSidePx(size[0], "calibration key 'S_rect_00' width", file),
                        imageSidePx(size[1], "calibration key 'S_rect_00' height", file)};
  checkRig(rig, file.string());
  *T_rect0_cam0 = geometry::makeTransform(R_rect0_cam0, geometry::Vec3::Zero());
  return rig;
}

/// The timestamps of one camera, one line per image of its data/ folder, increasing.
std::vector<double> readTimestamps(const fs::path& camera) {
  const fs::path file = camera / "timestamps.txt";
  requireFile(file, "timestamps");
  std::vector<double> times;
  const auto lines = readLines(file, "timestamps");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const double t = parseKittiTimestamp(lines[i], file.string() + ":" + std::to_string(i + 1));
    checkTimestampOrder(t, times.empty() ? std::nullopt : std::optional(times.back()), file, i + 1);
    times.push_back(t);
  }
  char next[32];
  std::snprintf(next, sizeof next, "%010zu.png", times.size());
  checkTimestampCount(times.size(), camera / "data" / next, file);
  return times;
}

std::vector<fs::path> frameFiles(const fs::path& folder, std::size_t count) {
  requireDirectory(folder, "image");
  std::vector<fs::path> files;
  char name[32];
  for (std::size_t i = 0; i < count; ++i) {
    std::snprintf(name, sizeof(name), "%010zu.png", i);
    files.push_back(folder / name);
  }
  return files;
}

OxtsPacket readOxts(const fs::path& file) {
  requireFile(file, "oxts");
  const auto lines = readLines(file, "oxts");
  std::vector<double> v;
  if (lines.empty() || !parseNumbers(lines[0], &v) || v.size() < 6) {
    throw DatasetError(file.string() + ": malformed oxts record (need lat lon alt roll pitch yaw)");
  }
  if (std::abs(v[0]) > 89.0 || std::abs(v[1]) > 180.0 || std::abs(v[2]) > 1e5)
    throw DatasetError(file.string() + ": oxts latitude, longitude or altitude out of range");
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

/// The oxts fixes of every frame, or none without an oxts/data folder.
std::vector<OxtsPacket> readOxtsFixes(const fs::path& sync, std::size_t count) {
  const fs::path oxts = sync / "oxts" / "data";
  std::vector<OxtsPacket> packets;
  if (!fs::is_directory(oxts)) return packets;
  char name[32];
  for (std::size_t i = 0; i < count; ++i) {
    std::snprintf(name, sizeof(name), "%010zu.txt", i);
    packets.push_back(readOxts(oxts / name));
  }
  return packets;
}

std::vector<Transform> readImuPoses(const fs::path& calib_dir, std::string* source) {
  const fs::path file = calib_dir / "gt_poses_imu_from_oxts_kitti_format.txt";
  if (!fs::exists(file)) return {};
  std::vector<Transform> poses;
  const auto lines = readLines(file, "ground truth");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<double> v;
    if (lines[i].empty()) continue;
    if (!parseNumbers(lines[i], &v) || v.size() != 12) {
      throw DatasetError(file.string() + ":" + std::to_string(i + 1) + ": expected 12 numbers");
    }
    poses.push_back(transformFromRowMajor(v));
  }
  *source = "gt_poses_imu_from_oxts_kitti_format.txt via calibration chain";
  return poses;
}

}  // namespace

std::optional<fs::path> findKittiSyncFolder(const fs::path& dir) {
  if (fs::is_directory(dir / "image_00")) return dir;
  if (!fs::is_directory(dir)) return std::nullopt;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.ends_with("_sync") &&
        fs::is_directory(entry.path() / "image_00")) {
      return entry.path();
    }
  }
  return std::nullopt;
}

double parseKittiTimestamp(const std::string& text, const std::string& where) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0.0;
  if (std::sscanf(text.c_str(), "%d-%d-%d %d:%d:%lf", &y, &mo, &d, &h, &mi, &s) != 6) {
    throw DatasetError(where + ": malformed timestamp '" + text + "'");
  }
  using namespace std::chrono;
  const bool in_range = y >= 1900 && y <= 9999 && mo >= 1 && mo <= 12 && d >= 1 && d <= 31 &&
                        h >= 0 && h <= 23 && mi >= 0 && mi <= 59 && s >= 0.0 && s < 61.0;
  const year_month_day date{year{in_range ? y : 1970}, month{static_cast<unsigned>(mo)},
                            day{static_cast<unsigned>(d)}};
  if (!in_range || !date.ok())
    throw DatasetError(where + ": timestamp '" + text + "' is not a valid date and time");
  const double day_seconds =
      static_cast<double>(sys_days{date}.time_since_epoch().count()) * 86400.0;
  return day_seconds + h * 3600.0 + mi * 60.0 + s;
}

namespace {

/// The devkit's pose of a packet in the Mercator frame of scale cos(lat0).
Transform mercatorPose(const OxtsPacket& p, double scale) {
  constexpr double kEarthRadius = 6378137.0;
  constexpr double kDeg = std::numbers::pi / 180.0;
  const Eigen::Vector3d t(scale * p.lon * kDeg * kEarthRadius,
                          scale * kEarthRadius * std::log(std::tan((90.0 + p.lat) * kDeg / 2.0)),
                          p.alt);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(p.pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(p.roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return geometry::makeTransform(R, t);
}

}  // namespace

Transform oxtsPose(const OxtsPacket& packet, const OxtsPacket& origin) {
  const double scale = std::cos(origin.lat * std::numbers::pi / 180.0);
  return mercatorPose(origin, scale).inverse() * mercatorPose(packet, scale);
}

std::vector<Transform> oxtsToPoses(const std::vector<OxtsPacket>& packets) {
  std::vector<Transform> poses;
  for (const OxtsPacket& p : packets) poses.push_back(oxtsPose(p, packets.front()));
  return poses;
}

std::unique_ptr<StereoDataset> openKittiRaw(const fs::path& dir) {
  const KittiPaths paths = locate(dir);
  DatasetContents c;
  c.layout = "kitti-raw";
  c.root = paths.sync;
  c.name = folderName(dir);
  Transform T_rect0_cam0;
  c.rig = readRig(paths.calib / "calib_cam_to_cam.txt", &T_rect0_cam0);
  c.timestamps = readTimestamps(paths.sync / "image_00");
  const auto right_times = readTimestamps(paths.sync / "image_01");
  if (right_times.size() != c.timestamps.size()) {
    throw DatasetError(paths.sync.string() + ": left/right count mismatch: image_00 has " +
                       std::to_string(c.timestamps.size()) + " timestamps, image_01 has " +
                       std::to_string(right_times.size()));
  }
  c.left_files = frameFiles(paths.sync / "image_00" / "data", c.timestamps.size());
  c.right_files = frameFiles(paths.sync / "image_01" / "data", c.timestamps.size());
  const fs::path imu_velo = paths.calib / "calib_imu_to_velo.txt";
  const fs::path velo_cam = paths.calib / "calib_velo_to_cam.txt";
  if (fs::exists(imu_velo) && fs::exists(velo_cam)) {
    const Transform T_cam0_velo = rigidFromCalib(velo_cam);
    const Transform T_imu_c = (T_rect0_cam0 * T_cam0_velo * rigidFromCalib(imu_velo)).inverse();
    c.T_v_c = T_imu_c;
    GroundTruth gt;
    const std::vector<OxtsPacket> fixes = readOxtsFixes(paths.sync, c.timestamps.size());
    std::vector<Transform> T_w_imu;
    if (!fixes.empty()) {
      gt.source = "oxts RTK GPS/IMU via calibration chain";
      gt.frame = TruthFrame::kGeodetic;
      gt.geodetic = GeodeticTruth{{fixes.begin(), fixes.end()}, fixes.front(), T_imu_c};
      T_w_imu = oxtsToPoses(fixes);
    } else {
      gt.frame = TruthFrame::kOwnStart;  // the pose file starts at the identity
      T_w_imu = readImuPoses(paths.calib, &gt.source);
    }
    for (const Transform& T : T_w_imu) gt.T_w_c.emplace_back(T * T_imu_c);
    if (!gt.T_w_c.empty()) c.ground_truth = gt;
  }
  return std::make_unique<FileStereoDataset>(std::move(c));
}

}  // namespace vtr::io
