#pragma once
// Our own recording layout (also written by the simulator, see
// VtrDatasetWriter and docs/data-formats.md):
//
//   DIR/rig.yaml                  rectified stereo rig (rig_file.hpp), optional T_v_c
//   DIR/left/%06d.png             rectified 8-bit gray left images
//   DIR/right/%06d.png            rectified 8-bit gray right images
//   DIR/stereo/%06d.png           instead of left/ and right/ when rig.yaml says
//                                 `frames: side-by-side`: left half | right half
// When rig.yaml has a `raw` section the images are raw (distorted, unrectified)
// and load() undistorts and rectifies them to the rig.
//   DIR/times.txt                 one timestamp (s) per line, one line per frame
//   DIR/groundtruth_camera.tum    optional T_w_c of the left camera, one per frame
//   DIR/groundtruth_vehicle.tum   optional T_w_v, used when the camera file is absent
//                                 (T_w_c = T_w_v * T_v_c, needs T_v_c in rig.yaml)
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>

#include "vtr/io/rig_file.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/trajectory_io.hpp"

namespace vtr::io {

/// True when `dir` has rig.yaml and times.txt.
bool looksLikeVtrDataset(const std::filesystem::path& dir);

/// Opens a vtr-layout recording; throws DatasetError.
std::unique_ptr<StereoDataset> openVtrDataset(const std::filesystem::path& dir);

/// Writes a vtr-layout recording frame by frame; finish() writes times.txt and
/// the ground-truth files. The folder is created if needed.
class VtrDatasetWriter {
 public:
  VtrDatasetWriter(std::filesystem::path dir, const camera::StereoRig& rig,
                   const std::optional<geometry::Transform>& T_v_c = std::nullopt);
  /// A recording of raw images (rig_file.raw set) and/or side-by-side frames.
  VtrDatasetWriter(std::filesystem::path dir, RigFile rig_file);
  /// Adds one frame (CV_8UC1 images of RigFile::storedImageSize(): the raw
  /// size for a raw recording, else the rig's).
  void add(const cv::Mat& left, const cv::Mat& right, double timestamp,
           const std::optional<geometry::Transform>& T_w_c = std::nullopt,
           const std::optional<geometry::Transform>& T_w_v = std::nullopt);
  void finish();

 private:
  std::filesystem::path dir_;
  RigFile rig_file_;
  std::vector<double> times_;
  std::vector<StampedPose> camera_gt_, vehicle_gt_;
};

}  // namespace vtr::io
