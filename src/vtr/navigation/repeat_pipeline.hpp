#pragma once
// The repeat pass (design.md section 4, paper section III-B): one submap in memory (the
// next one loading on a std::async as soon as the current one is entered), and per frame
//
//   StereoFrame ──> VO increment T_prev_c ──> prior T_m_c = T_m_c_prev * T_prev_c
//     ──> localize against the current submap (gated) or dead-reckon on VO alone
//     ──> T_m_v = T_m_c * T_c_v ──> (x, y, theta) in the submap's p frame (eqs. 9-11)
//     ──> RouteManager (closest pose, handoff, stops) ──> PathTracker ──> (v, omega)
//
// Handoff at the middle of the current path: the next submap (already loaded) replaces
// the landmarks, the reference path and T_m_p, and the camera pose is carried across the
// explicit edge between the two submaps, T_mnew_c = T_mnew_mold * T_mold_c, never
// through a global frame. The handoff happens on the frame it falls due: if the next
// submap were still loading, that frame waits for it (counted as a handoff wait), so no
// frame is ever skipped or processed against the wrong submap.
//
// Bad starts are refused with RepeatRefused before any command: a missing or corrupt
// map (MapStore's checks), a map taught with another rig, a start that does not localize
// within start_attempts frames (zero command meanwhile) or that puts the vehicle more
// than max_start_distance_m from the path.
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtr/control/path_tracker.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/navigation/map_localizer.hpp"
#include "vtr/navigation/repeat_types.hpp"
#include "vtr/navigation/route_manager.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::navigation {

/// A repeat pass that must not start (bad map, other rig, start far from the route).
class RepeatRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RepeatPipeline {
 public:
  /// Opens the store read-only and checks it against `rig`. Throws RepeatRefused naming
  /// the file and the problem. localizer: nullptr = localization::SubmapLocalizer.
  RepeatPipeline(const std::filesystem::path& store_file, const camera::StereoRig& rig,
                 control::Direction direction, RepeatConfig config = {},
                 std::unique_ptr<MapLocalizer> localizer = nullptr);
  ~RepeatPipeline();

  /// One stereo pair: extraction, VO, then process(). dt: seconds since the last frame.
  RepeatFrame processImages(const cv::Mat& left, const cv::Mat& right, double timestamp, double dt);
  /// One frame whose features and VO estimate are given. The first calls localize the
  /// start (record.starting, zero command) and throw RepeatRefused if it is bad.
  RepeatFrame process(const vision::StereoFrame& frame, const odometry::FrameEstimate& estimate,
                      double dt, RepeatStageTimes times = {});

  bool finished() const { return route_.finished(); }
  const RouteStatus& status() const { return route_.status(); }
  const map::MapMetadata& metadata() const { return store_.metadata(); }
  const std::vector<map::SubmapId>& route() const { return chain_; }
  std::size_t handoffs() const { return handoffs_; }
  /// Handoffs that had to wait for the next submap's load to finish.
  std::size_t handoffWaits() const { return handoff_waits_; }
  /// The submap currently in memory (nullptr before the start).
  std::shared_ptr<const map::Submap> currentSubmap() const { return current_; }

 private:
  void startRoute(const vision::StereoFrame& frame, RepeatFrame& record);
  void localizeFrame(const vision::StereoFrame& frame, const odometry::FrameEstimate& estimate,
                     RepeatFrame& record);
  void preloadNext();
  bool tryHandoff(bool& waited);
  control::Pose2D poseInP() const;

  map::MapStore store_;
  camera::StereoRig rig_;
  control::Direction direction_;
  RepeatConfig config_;
  std::unique_ptr<MapLocalizer> localizer_;
  std::unique_ptr<vision::StereoExtractor> extractor_;
  std::unique_ptr<odometry::VisualOdometry> vo_;
  std::vector<map::SubmapId> chain_;
  RouteManager route_;
  control::PathTracker tracker_;
  geometry::Transform T_c_v_;
  geometry::Transform T_m_c_ = geometry::Transform::Identity();
  std::shared_ptr<const map::Submap> current_;
  std::optional<map::SubmapId> next_id_;
  std::future<std::shared_ptr<const map::Submap>> next_;
  bool started_ = false;
  bool last_localized_ = false;
  std::size_t frames_ = 0;
  std::size_t handoffs_ = 0;
  std::size_t handoff_waits_ = 0;
  int start_failures_ = 0;
};

/// The submap ids of a store in route order, following its explicit edges. Throws
/// RepeatRefused naming the file when the chain is broken.
std::vector<map::SubmapId> routeChain(const map::MapStore& store);

/// The edge transform T_mto_mfrom between two neighbouring submaps, from either's edges.
std::optional<geometry::Transform> edgeTransform(const map::Submap& from, const map::Submap& to);

/// Reference path of a submap as tracker poses.
std::vector<control::Pose2D> referencePath2d(const map::Submap& submap);

}  // namespace vtr::navigation
