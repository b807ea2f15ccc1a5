#include "vtr/calibration/calibration_summary.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace vtr::calibration {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string line(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* pattern, ...) {
  char s[512];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(s, sizeof(s), pattern, args);
  va_end(args);
  return std::string(s) + "\n";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::string cameraLine(const char* name, const camera::RawCamera& c) {
  std::string d;
  for (double k : c.distortion) {
    char s[32];
    std::snprintf(s, sizeof(s), " %.4f", k);
    d += s;
  }
  return line("%s camera: fx %.2f fy %.2f cx %.2f cy %.2f px, distortion (k1 k2 p1 p2 k3)%s", name,
              c.K(0, 0), c.K(1, 1), c.K(0, 2), c.K(1, 2), d.c_str());
}

std::string pairTable(const CalibrationRun& run) {
  std::vector<double> errors;
  for (const PairResult& p : run.calibration.pairs) errors.push_back(p.rms_left + p.rms_right);
  const double typical = median(errors);
  std::string out = "pair        left RMS px  right RMS px  baseline mm (this pair alone)\n";
  auto result = [&](const std::string& name) {
    return std::find_if(run.calibration.pairs.begin(), run.calibration.pairs.end(),
                        [&](const PairResult& p) { return p.name == name; });
  };
  for (const PairDetection& d : run.detections) {
    const auto p = result(d.pair.name);
    if (!d.used || p == run.calibration.pairs.end()) {
      out += line("%-10s  not used: %s (%s)", d.pair.name.c_str(), d.problem.c_str(),
                  d.pair.left.filename().string().c_str());
      continue;
    }
    const bool high = p->rms_left + p->rms_right > 2.0 * typical;
    out += line("%-10s  %11.3f  %12.3f  %8.2f%s", d.pair.name.c_str(), p->rms_left, p->rms_right,
                1000.0 * p->baseline,
                high ? "   <- over twice the median error: blurred, or the board moved?" : "");
  }
  return out;
}

}  // namespace

std::string formatCalibration(const CalibrationRun& run, const BoardConfig& board) {
  const StereoCalibration& c = run.calibration;
  const camera::RawStereo& raw = c.rectified.raw;
  const camera::StereoRig& rig = c.rectified.rig;
  std::string out = pairTable(run);
  std::size_t corners = 0;
  for (const PairDetection& d : run.detections) corners += d.used ? d.left.corners.size() : 0;
  out += line("used %zu of %zu pairs (%zu corners each camera)", c.pairs.size(),
              run.detections.size(), corners);
  out += line("per-camera calibration RMS: left %.3f px, right %.3f px", c.mono_rms_left,
              c.mono_rms_right);
  out += line("stereo calibration RMS: %.3f px (both cameras, all corners)", c.rms);
  out += cameraLine("left ", raw.left) + cameraLine("right", raw.right);
  const geometry::Vec3 p_l_r = raw.T_r_l.inverse().translation();
  out += line("right camera in the left camera frame: x %.2f y %.2f z %.2f mm, turned %.3f deg",
              1000.0 * p_l_r.x(), 1000.0 * p_l_r.y(), 1000.0 * p_l_r.z(),
              Eigen::AngleAxisd(raw.T_r_l.linear()).angle() * kDeg);
  std::vector<double> baselines;
  for (const PairResult& p : c.pairs) baselines.push_back(p.baseline);
  out += line("baseline %.2f mm (each pair's own board poses: median %.2f, %.2f to %.2f mm)",
              1000.0 * rig.baseline, 1000.0 * median(baselines),
              1000.0 * *std::min_element(baselines.begin(), baselines.end()),
              1000.0 * *std::max_element(baselines.begin(), baselines.end()));
  out += line("rectified rig: f %.2f px, cx %.2f cy %.2f, %dx%d, baseline %.5f m", rig.fx, rig.cx,
              rig.cy, rig.width, rig.height, rig.baseline);
  out += line(
      "on the board corners: rectified rows differ by %.3f px (median, max %.2f); squares "
      "triangulate to %.2f mm (board %.2f mm)",
      run.check.median_row_offset, run.check.max_row_offset, 1000.0 * run.check.square,
      1000.0 * board.square);
  out += line(
      "views: corners span %.0f %% x %.0f %% of the image, board %.2f to %.2f m away, "
      "board planes up to %.0f deg apart",
      100.0 * c.spread.coverage_x, 100.0 * c.spread.coverage_y, c.spread.nearest, c.spread.farthest,
      c.spread.normal_spread_deg);
  return out;
}

}  // namespace vtr::calibration
