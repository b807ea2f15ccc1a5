#pragma once
// The common reader behind every layout: a list of left/right image files,
// their timestamps, a rectified rig, and optional ground truth and mount. The
// layout-specific openers (kitti_raw_dataset.hpp, ...) only fill in
// DatasetContents; this class checks it and serves the frames. When `rectify`
// is set (raw images: EuRoC, a vtr recording with a raw rig) load() remaps both
// images with the precomputed undistort-rectify maps. When `side_by_side` is
// set, left_files[i] holds both images (left half, right half) and
// right_files[i] names the same file.
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vtr/camera/raw_stereo.hpp"
#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {

struct DatasetContents {
  std::string name;
  std::string layout;
  std::filesystem::path root;
  camera::StereoRig rig;
  std::optional<geometry::Transform> T_v_c;
  std::vector<std::filesystem::path> left_files;
  std::vector<std::filesystem::path> right_files;
  std::vector<double> timestamps;
  std::optional<GroundTruth> ground_truth;
  std::optional<camera::StereoRemap> rectify;  ///< raw -> rectified, in_size = raw size
  bool side_by_side = false;
};

class FileStereoDataset : public StereoDataset {
 public:
  /// Checks the contents (rig, counts, every frame file present); throws DatasetError.
  explicit FileStereoDataset(DatasetContents contents);

  std::string name() const override { return c_.name; }
  std::string layout() const override { return c_.layout; }
  const camera::StereoRig& rig() const override { return c_.rig; }
  std::optional<geometry::Transform> T_v_c() const override { return c_.T_v_c; }
  std::size_t size() const override { return c_.left_files.size(); }
  double timestamp(std::size_t i) const override;
  camera::StereoPair load(std::size_t i) const override;
  std::optional<GroundTruth> groundTruth() const override { return c_.ground_truth; }

 private:
  void checkIndex(std::size_t i) const;
  DatasetContents c_;
};

}  // namespace vtr::io
