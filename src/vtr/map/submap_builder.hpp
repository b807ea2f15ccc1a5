#pragma once
// Cuts the teach pass into a chain of overlapping submaps (design.md section 3,
// paper section III-A).
//
// Fed one (StereoFrame, FrameEstimate) pair per frame, it turns camera poses
// into vehicle poses, T_o_v = T_o_c T_c_v (eqs. 3-4), keeps a reference pose
// whenever the vehicle is min_spacing_m from the last one, and accumulates
// every tracked landmark (mean position, latest descriptor, observation
// count). When the reference path reaches path_length_m it finishes a submap:
// drops landmarks seen in fewer than min_track_frames frames, fits the ground
// plane (eq. 5), builds the projection frame and the reference path in it
// (eqs. 6-11), caps the landmarks, links the submap to the previous one and
// keeps the poses from the last one at or before (1 - overlap) of the path
// (with their observations) as the start of the next submap. The overlap is
// thus at least `overlap` (exactly 50% when the spacing divides the path), so
// the middle of a submap's path, where the repeat pass hands over, always lies
// in the next submap:
//
//   submap k   : |----------|----------|
//   submap k+1 :            |----------|----------|
//                 0        2.5 m      5 m
//
// Only the submap being built is held in memory.
#include <cstdint>
#include <optional>

#include "vtr/geometry/se3.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/map/submap_builder_config.hpp"
#include "vtr/map/track_window.hpp"
#include "vtr/odometry/frame_estimate.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::map {

class SubmapBuilder {
 public:
  /// T_c_v: the camera mount (vehicle x forward, y left, z up). Throws
  /// std::invalid_argument for a bad config.
  SubmapBuilder(const geometry::Transform& T_c_v, const SubmapBuilderConfig& config = {},
                SubmapId first_id = {0});

  /// Adds one frame; returns the submap it finished, if any. Throws
  /// std::invalid_argument when the frame and estimate do not fit together.
  std::optional<Submap> add(const vision::StereoFrame& frame,
                            const odometry::FrameEstimate& estimate);

  /// Ends the route: the last partial submap if it has >= 2 reference poses
  /// and at least one that no earlier submap holds.
  std::optional<Submap> flush();

  const SubmapBuilderConfig& config() const { return config_; }
  /// Reference poses and length of the submap being built.
  std::size_t referencePoses() const { return window_.size(); }
  double pathLength() const { return path_length_m_; }
  std::size_t submapsFinished() const {
    return static_cast<std::size_t>(next_id_.value - first_id_.value);
  }

 private:
  void checkInput(const vision::StereoFrame& frame, const odometry::FrameEstimate& estimate);
  void maybeAddReference(const odometry::FrameEstimate& estimate);
  Submap finish();
  void keepOverlap();

  geometry::Transform T_c_v_;
  SubmapBuilderConfig config_;
  SubmapId first_id_;
  SubmapId next_id_;
  TrackWindow window_;
  double path_length_m_ = 0.0;
  std::size_t poses_since_emit_ = 0;
  int descriptor_bytes_ = 0;
  std::optional<std::pair<SubmapId, geometry::Transform>> previous_;  ///< id, T_o_m
};

}  // namespace vtr::map
