#pragma once
// A recorded stereo sequence on disk, whatever its layout: rectified 8-bit
// gray image pairs, their timestamps, the rectified stereo rig and, when the
// recording has it, ground truth for the left camera. openDataset() detects
// the layout (KITTI raw, Karlsruhe, EuRoC/ASL, our own "vtr" layout; see
// docs/data-formats.md) and returns the matching reader.
//
// Readers check their input when opened (folder, calibration, frame files,
// left/right counts) and when loading (unreadable image, wrong size) and throw
// DatasetError with a message that names the file and the problem.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::io {

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StereoImages {
  cv::Mat left;            ///< CV_8UC1, rectified
  cv::Mat right;           ///< CV_8UC1, rectified
  double timestamp = 0.0;  ///< seconds
};

struct GroundTruth {
  /// Pose of the LEFT (rectified) camera in some world frame w, one entry per
  /// frame, nullopt where the recording has none.
  std::vector<std::optional<geometry::Transform>> T_w_c;
  bool translation_only = false;  ///< rotation part meaningless (Karlsruhe)
  std::string source;             ///< e.g. "oxts RTK via calibration chain"
};

class StereoDataset {
 public:
  virtual ~StereoDataset() = default;
  /// Folder name of the recording.
  virtual std::string name() const = 0;
  /// "kitti-raw" | "karlsruhe" | "euroc" | "vtr".
  virtual std::string layout() const = 0;
  /// Rig of the rectified images that load() returns.
  virtual const camera::StereoRig& rig() const = 0;
  /// Camera mount in the vehicle frame (x forward, y left, z up), if known.
  virtual std::optional<geometry::Transform> T_v_c() const = 0;
  virtual std::size_t size() const = 0;
  /// Timestamp of frame i in seconds.
  virtual double timestamp(std::size_t i) const = 0;
  /// Loads frame i; throws DatasetError naming the file and the problem.
  virtual StereoImages load(std::size_t i) const = 0;
  virtual std::optional<GroundTruth> groundTruth() const = 0;
};

/// Detects the layout of `dir` and opens it; throws DatasetError
/// ("<dir>: not a stereo dataset: ...") when no layout fits.
std::unique_ptr<StereoDataset> openDataset(const std::filesystem::path& dir);

}  // namespace vtr::io
