#pragma once
// The passes of a console session, frame by frame (an inline observer: it must see every
// frame, and a point costs a few numbers): for the map the pose in the submap's frame, for
// the plots the errors, inliers and cost against distance, and with ground truth (the
// simulator) the true lateral error against the route's taught track. When a pass ends its
// report is written on the console's worker, into MAPS/reports/ROUTE/pass-N (N the store's
// pass id, so the route catalogue links it), and a finished teach keeps its true track beside
// the map (MAPS/ROUTE.teach_gt.tum) for the repeats that follow.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "vtr/geometry/pose2d.hpp"
#include "vtr/io/trajectory_io.hpp"
#include "vtr/observers/repeat_observers.hpp"
#include "vtr/runtime/observer.hpp"
#include "vtr/runtime/task_worker.hpp"

namespace vtr::console {

struct TrackPoint {
  double distance = 0.0;    ///< m: along the route (repeat) or taught (teach)
  std::int64_t submap = 0;  ///< repeat: the frame of pose (its projection frame p); teach: -1
  geometry::Pose2D pose;    ///< repeat: in the submap's p; teach: from VO, from the start
  double lateral = 0.0;     ///< m, estimated
  double heading_deg = 0.0;
  std::optional<double> true_lateral;  ///< m, against the taught track (simulator)
  int inliers = 0;
  double ms = 0.0;  ///< processing of the frame
  bool localized = false;
  bool handoff = false;
  bool starting = false;
};

struct PassRecord {
  std::uint64_t id = 0;
  std::string route;
  std::string kind;  ///< "teach" or "repeat"
  bool reverse = false;
  std::vector<TrackPoint> points;
  std::optional<runtime::PassOutcome> outcome;
  std::string report;  ///< URL of its report once written ("/reports/ROUTE/pass-N/index.html")
};

class PassHistory final : public runtime::Observer {
 public:
  /// maps: the map folder; world_track: the world's route as a track, for true errors when a
  /// route has no taught track of its own (empty: none).
  PassHistory(std::filesystem::path maps, std::vector<io::StampedPose> world_track);
  ~PassHistory() override;

  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  void onOutcome(const runtime::PassOutcome& outcome) override;

  /// Every pass of the session, without points (newest last).
  std::vector<PassRecord> passes() const;
  /// One pass with its points from `from` on (nothing for an unknown id).
  std::optional<PassRecord> pass(std::uint64_t id, std::size_t from = 0) const;
  /// The newest point of the pass running, if any.
  std::optional<TrackPoint> latest() const;

 private:
  struct Current;
  /// The passes, shared with the report jobs (which may outlive a stopped console).
  struct Shared {
    std::filesystem::path maps;
    std::mutex mutex;
    std::vector<PassRecord> passes;
  };
  void begin(const runtime::Snapshot& s);
  static void writeReports(const std::shared_ptr<Shared>& shared, PassRecord record,
                           const std::shared_ptr<Current>& current);

  std::vector<io::StampedPose> world_track_;
  std::shared_ptr<Shared> shared_;
  std::shared_ptr<Current> current_;  ///< processing thread
  runtime::TaskWorker reports_{"vtr-reports"};
};

}  // namespace vtr::console
