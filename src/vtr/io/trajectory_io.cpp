#include "vtr/io/trajectory_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/output_file.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

bool isDataLine(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first != std::string::npos && line[first] != '#';
}

std::string lineRef(const fs::path& file, std::size_t line) {
  return file.string() + ":" + std::to_string(line);
}

StampedPose kittiPose(const std::vector<double>& v, const std::string& where) {
  if (v.size() != 12) {
    throw std::runtime_error(where + ": expected 12 numbers (KITTI 3x4 row-major), got " +
                             std::to_string(v.size()));
  }
  StampedPose p;
  p.T = transformFromRowMajor(v);
  const Eigen::Matrix3d C = p.T.linear();
  if ((C * C.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-3 || C.determinant() < 0) {
    throw std::runtime_error(where + ": rotation part is not a rotation matrix");
  }
  return p;
}

StampedPose tumPose(const std::vector<double>& v, const std::string& where) {
  if (v.size() != 8) {
    throw std::runtime_error(where + ": expected 8 numbers (TUM t tx ty tz qx qy qz qw), got " +
                             std::to_string(v.size()));
  }
  Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
  if (std::abs(q.norm() - 1.0) > 1e-3) {
    throw std::runtime_error(where + ": quaternion is not unit length (norm " +
                             std::to_string(q.norm()) + ")");
  }
  StampedPose p;
  p.t = v[0];
  p.T = geometry::makeTransform(q.normalized().toRotationMatrix(), {v[1], v[2], v[3]});
  return p;
}

}  // namespace

void writeTrajectory(const fs::path& file, const std::vector<StampedPose>& poses,
                     TrajectoryFormat format) {
  OutputFile output(file);  // the old file stays until the new one is whole
  std::ostream& out = output.stream();
  out.precision(17);
  for (const StampedPose& p : poses) {
    const Eigen::Matrix4d& m = p.T.matrix();
    if (format == TrajectoryFormat::kKitti) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) out << (r + c ? " " : "") << m(r, c);
      }
    } else {
      const Eigen::Quaterniond q(p.T.linear());
      const Eigen::Vector3d t = p.T.translation();
      out << p.t << " " << t.x() << " " << t.y() << " " << t.z() << " " << q.x() << " " << q.y()
          << " " << q.z() << " " << q.w();
    }
    out << "\n";
  }
  output.commit();
}

std::vector<StampedPose> readTrajectory(const fs::path& file, TrajectoryFormat format) {
  if (!fs::is_regular_file(file)) throw std::runtime_error(file.string() + ": file not found");
  const auto lines = readLines(file, "trajectory");
  std::vector<StampedPose> poses;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!isDataLine(lines[i])) continue;
    const std::string where = lineRef(file, i + 1);
    std::vector<double> v;
    if (!parseNumbers(lines[i], &v)) throw std::runtime_error(where + ": not a list of numbers");
    for (double x : v) {
      if (!std::isfinite(x)) throw std::runtime_error(where + ": non-finite number");
    }
    poses.push_back(format == TrajectoryFormat::kKitti ? kittiPose(v, where) : tumPose(v, where));
  }
  return poses;
}

std::optional<TrajectoryFormat> detectTrajectoryFormat(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw std::runtime_error(file.string() + ": file not found");
  for (const std::string& line : readLines(file, "trajectory")) {
    if (!isDataLine(line)) continue;
    std::vector<double> v;
    if (!parseNumbers(line, &v)) return std::nullopt;
    if (v.size() == 12) return TrajectoryFormat::kKitti;
    if (v.size() == 8) return TrajectoryFormat::kTum;
    return std::nullopt;
  }
  return std::nullopt;
}

TrajectoryFormat parseTrajectoryFormat(const std::string& name) {
  if (name == "kitti") return TrajectoryFormat::kKitti;
  if (name == "tum") return TrajectoryFormat::kTum;
  throw std::invalid_argument("unknown trajectory format '" + name + "' (use kitti or tum)");
}

const char* toString(TrajectoryFormat format) {
  return format == TrajectoryFormat::kKitti ? "kitti" : "tum";
}

}  // namespace vtr::io
