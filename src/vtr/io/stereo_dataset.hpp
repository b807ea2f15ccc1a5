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

#include "vtr/camera/stereo_pair.hpp"
#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::io {

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A GNSS/INS fix: latitude and longitude (degrees), altitude (m), roll, pitch, yaw (rad).
struct GeodeticPose {
  double lat = 0, lon = 0, alt = 0, roll = 0, pitch = 0, yaw = 0;
};

/// Where a recording's world frame w is, so that the ground truths of two recordings can be
/// put in one frame before they are compared (ground_truth_frame.hpp).
enum class TruthFrame {
  kShared,    ///< a fixed frame of the place (a Vicon room, a simulator world, ENU)
  kGeodetic,  ///< from GNSS fixes: w is this recording's first fix (GeodeticTruth)
  kOwnStart,  ///< w is this recording's own first pose, nothing more is known
};

/// GNSS ground truth as fixes, to re-express it in another recording's frame.
struct GeodeticTruth {
  std::vector<std::optional<GeodeticPose>> fixes;  ///< per frame
  GeodeticPose origin;                             ///< the fix that defines w
  geometry::Transform T_body_c;                    ///< left camera in the GNSS/INS body frame
};

struct GroundTruth {
  /// Pose of the LEFT (rectified) camera in some world frame w, one entry per
  /// frame, nullopt where the recording has none.
  std::vector<std::optional<geometry::Transform>> T_w_c;
  bool translation_only = false;  ///< rotation part meaningless (Karlsruhe)
  std::string source;             ///< e.g. "oxts RTK via calibration chain"
  TruthFrame frame = TruthFrame::kShared;
  std::optional<GeodeticTruth> geodetic;  ///< with TruthFrame::kGeodetic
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
  virtual camera::StereoPair load(std::size_t i) const = 0;
  virtual std::optional<GroundTruth> groundTruth() const = 0;
};

/// Detects the layout of `dir` and opens it; throws DatasetError
/// ("<dir>: not a stereo dataset: ...") when no layout fits.
std::unique_ptr<StereoDataset> openDataset(const std::filesystem::path& dir);

}  // namespace vtr::io
