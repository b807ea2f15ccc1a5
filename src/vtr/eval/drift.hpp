#pragma once
// Visual-odometry drift against ground truth (design.md section 7), the one
// definition every command and benchmark uses:
//
// * Segment errors, KITTI odometry style (Geiger et al., CVPR 2012): for every
//   start frame i (every `start_step` frames) and segment length L, j is the
//   first frame whose ground-truth path distance from i is >= L, and
//     E = (T_gt_i^-1 T_gt_j)^-1 (T_est_i^-1 T_est_j),
//   translation error = |t(E)| / L (reported in %), rotation error = angle(E) / L
//   (reported in deg/m). Per length: mean over its segments; "mean" is the
//   mean of the per-length means (lengths without a segment are left out).
// * Translation-only ground truth (Karlsruhe: no usable attitude): the
//   estimate is rotated by the rotation R of the SE(3) least-squares
//   alignment (alignment.hpp) and the translation error of a segment is
//   |(p_gt_j - p_gt_i) - R (p_est_j - p_est_i)| / L. No rotation error.
// * Final position error: both trajectories aligned at their first paired
//   pose (translation-only: first position plus R), error of the last paired
//   pose, also as % of the ground-truth path length.
// * ATE: RMSE of positions after the SE(3) (rigid, no scale) alignment.
//
// Only frames where both the estimate and the ground truth exist are used;
// path distances are summed over those frames in order.
#include <optional>
#include <string>
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::eval {

struct DriftConfig {
  std::vector<double> segment_lengths{10.0, 20.0, 50.0};  ///< metres, each > 0 and finite
  std::size_t start_step = 1;  ///< KITTI uses 10; short sequences use every frame
};

struct SegmentError {
  double length_m = 0.0;
  std::size_t count = 0;  ///< segments of this length found
  double translation_percent = 0.0;
  std::optional<double> rotation_deg_per_m;  ///< none for translation-only ground truth
};

struct DriftReport {
  std::size_t frames = 0;       ///< estimate frames
  std::size_t frames_used = 0;  ///< frames with both estimate and ground truth
  bool translation_only = false;
  double path_length_m = 0.0;  ///< ground truth, over the used frames
  std::vector<SegmentError> segments;
  std::optional<double> mean_translation_percent;
  std::optional<double> mean_rotation_deg_per_m;
  double final_error_m = 0.0;
  double final_error_percent = 0.0;
  double ate_rmse_m = 0.0;
};

/// Fewest frames with both an estimate and ground truth that evaluateDrift() accepts.
inline constexpr std::size_t kMinDriftFrames = 2;

/// Frames (over the shorter of the two) where both the ground truth and the estimate have
/// a pose: evaluateDrift() needs at least kMinDriftFrames.
std::size_t pairedFrameCount(const std::vector<std::optional<geometry::Transform>>& T_w_c_gt,
                             const std::vector<std::optional<geometry::Transform>>& T_o_c_est);

/// Drift of `T_o_c_est` (camera poses in any odometry frame) against
/// `T_w_c_gt` (same frames, same length). Throws std::invalid_argument when
/// the lengths differ or fewer than 2 frames have both.
DriftReport evaluateDrift(const std::vector<std::optional<geometry::Transform>>& T_w_c_gt,
                          const std::vector<std::optional<geometry::Transform>>& T_o_c_est,
                          bool translation_only, const DriftConfig& config = {});
DriftReport evaluateDrift(const std::vector<std::optional<geometry::Transform>>& T_w_c_gt,
                          const std::vector<geometry::Transform>& T_o_c_est, bool translation_only,
                          const DriftConfig& config = {});

/// The report as a small readable table (ends with a newline).
std::string formatDriftReport(const DriftReport& report);
/// The line printed instead of the table when only `paired` (< kMinDriftFrames) frames
/// have both an estimate and ground truth (ends with a newline).
std::string formatTooFewFramesNote(std::size_t paired);

}  // namespace vtr::eval
