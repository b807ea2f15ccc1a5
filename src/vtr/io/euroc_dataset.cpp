#include "vtr/io/euroc_dataset.hpp"

#include <cstdint>
#include <map>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/euroc_calibration.hpp"
#include "vtr/io/file_stereo_dataset.hpp"
#include "vtr/io/pose_interpolation.hpp"
#include "vtr/io/trajectory_io.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

/// Longest gap between two ground-truth samples that is interpolated over.
constexpr double kMaxGroundTruthGap = 0.1;

fs::path mavFolder(const fs::path& dir) {
  return fs::is_directory(dir / "mav0") ? dir / "mav0" : dir;
}

/// data.csv rows: timestamp_ns -> file name.
std::map<std::int64_t, std::string> readImageList(const fs::path& cam) {
  const fs::path file = cam / "data.csv";
  requireFile(file, "image list");
  std::map<std::int64_t, std::string> rows;
  const auto lines = readLines(file, "image list");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.find(',');
    try {
      std::size_t used = 0;
      const std::int64_t t = std::stoll(line.substr(0, comma), &used);
      if (comma == std::string::npos || used != comma) throw std::invalid_argument("no comma");
      const auto name_start = line.find_first_not_of(' ', comma + 1);
      rows[t] = line.substr(name_start == std::string::npos ? line.size() : name_start);
    } catch (const std::exception&) {
      throw DatasetError(file.string() + ":" + std::to_string(i + 1) +
                         ": expected 'timestamp_ns,filename'");
    }
  }
  return rows;
}

std::vector<StampedPose> readBodyPoses(const fs::path& folder, std::string* source) {
  if (!fs::is_directory(folder)) return {};
  const fs::path csv = folder / "data.csv";
  if (fs::exists(csv)) {
    std::vector<StampedPose> poses;
    const auto lines = readLines(csv, "ground truth");
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::vector<double> v;
      if (lines[i].empty() || lines[i][0] == '#') continue;
      if (!parseNumbers(lines[i], &v) || v.size() < 8) {
        throw DatasetError(csv.string() + ":" + std::to_string(i + 1) +
                           ": expected 'time_ns,px,py,pz,qw,qx,qy,qz,...'");
      }
      const Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
      poses.push_back({v[0] * 1e-9, geometry::makeTransform(q.normalized().toRotationMatrix(),
                                                            {v[1], v[2], v[3]})});
    }
    *source = csv.filename().string() + " body poses, interpolated";
    return poses;
  }
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().filename().string().ends_with("_tum.txt")) {
      try {
        *source = entry.path().filename().string() + " body poses, interpolated";
        return readTrajectory(entry.path(), TrajectoryFormat::kTum);
      } catch (const DatasetError&) {
        throw;
      } catch (const std::runtime_error& e) {
        throw DatasetError(e.what());
      }
    }
  }
  return {};
}

}  // namespace

bool looksLikeEuroc(const fs::path& dir) {
  const fs::path mav = mavFolder(dir);
  return fs::exists(mav / "cam0" / "data.csv") && fs::exists(mav / "cam1" / "data.csv");
}

std::unique_ptr<StereoDataset> openEuroc(const fs::path& dir) {
  const fs::path mav = mavFolder(dir);
  requireDirectory(mav / "cam0", "cam0");
  requireDirectory(mav / "cam1", "cam1");
  const AslCamera cam0 = readAslCamera(mav / "cam0" / "sensor.yaml");
  const AslCamera cam1 = readAslCamera(mav / "cam1" / "sensor.yaml");
  StereoRectification rect = rectifyStereo(cam0, cam1, (mav / "cam0" / "sensor.yaml").string());
  DatasetContents c;
  c.layout = "euroc";
  c.root = dir;
  c.name = folderName(dir);
  c.rig = rect.rig;
  c.rectify = std::move(rect.maps);
  const auto left = readImageList(mav / "cam0");
  const auto right = readImageList(mav / "cam1");
  for (const auto& [t, name] : left) {
    const auto match = right.find(t);
    if (match == right.end()) {
      throw DatasetError((mav / "cam1" / "data.csv").string() +
                         ": left/right count mismatch: no right image at time " +
                         std::to_string(t) + " ns of cam0 image " + name);
    }
    c.left_files.push_back(mav / "cam0" / "data" / name);
    c.right_files.push_back(mav / "cam1" / "data" / match->second);
    c.timestamps.push_back(static_cast<double>(t) * 1e-9);
  }
  GroundTruth gt;
  const auto T_w_b = readBodyPoses(mav / "state_groundtruth_estimate0", &gt.source);
  if (!T_w_b.empty()) {
    gt.T_w_c = interpolatePoses(T_w_b, c.timestamps, kMaxGroundTruthGap);
    for (auto& T : gt.T_w_c) {
      if (T) T = *T * rect.T_b_r0;
    }
    c.ground_truth = gt;
  }
  return std::make_unique<FileStereoDataset>(std::move(c));
}

}  // namespace vtr::io
