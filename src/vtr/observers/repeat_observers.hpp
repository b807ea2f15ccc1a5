#pragma once
// passes::Observers of a closed-loop repeat whose frames carry ground truth (the simulator): the
// repeat metrics of design.md section 7 (eval::summarizeRepeat) with the track for the report,
// and the per-frame CSV log. Both measure against the teach pass's true track.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/io/output_file.hpp"
#include "vtr/observers/truth_track.hpp"
#include "vtr/runtime/observer.hpp"

namespace vtr::observers {

/// The truth of one repeat frame against the teach track.
struct FrameTruth {
  eval::GroundTrack::Projection projection;
  double yaw = 0.0;
  double heading_error = 0.0;  ///< rad, yaw minus the track heading
};

/// Projects successive true poses onto the teach track (with a moving search hint).
class TruthProjector {
 public:
  explicit TruthProjector(const eval::GroundTrack& track) : track_(track) {}
  FrameTruth project(const geometry::Transform& T_w_v);

 private:
  const eval::GroundTrack& track_;
  std::optional<std::size_t> hint_;
};

struct RepeatResult {
  eval::RepeatSummary summary;
  eval::PassTrack track;
  std::vector<io::StampedPose> gt;    ///< true T_w_v per frame
  runtime::SensorFaultCounts faults;  ///< frames the runtime skipped or refused
  /// What storing the pass's experiences failed at (runtime::PassSummary::store_errors).
  std::vector<std::string> store_errors;
};

class RepeatMetricsObserver final : public runtime::Observer {
 public:
  RepeatMetricsObserver(std::string name, const std::vector<io::StampedPose>& teach_gt);
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  /// The summary and track so far (outcome from the last snapshot seen).
  RepeatResult result() const;

 private:
  void trackRejoin(const std::optional<double>& past_obstacle, double lateral);
  /// Detours, obstacle stops and turn backs along the distance driven.
  void noteEvents(const runtime::Snapshot& s, const navigation::RepeatFrame& r);

  std::string name_;
  eval::GroundTrack track_;
  TruthProjector projector_;
  std::vector<eval::RepeatSample> samples_;
  std::vector<io::StampedPose> gt_;
  double driven_ = 0.0;
  double stage_sums_[4] = {0, 0, 0, 0};  // extract, odometry, localize, control
  std::size_t handoffs_ = 0;
  std::size_t obstacle_stops_ = 0;
  std::size_t detours_ = 0;
  std::size_t pass_stops_ = 0, pass_detours_ = 0;        ///< of the pass on now
  std::size_t earlier_stops_ = 0, earlier_detours_ = 0;  ///< of passes before a turn back
  std::vector<bool> detouring_;                          ///< per sample
  std::vector<double> obstacle_stops_m_, turn_backs_m_;  ///< driven_ where they happened
  bool obstacle_stopped_ = false;                        ///< on the last processed frame
  runtime::PassId turned_back_;                          ///< the last pass marked turning back
  std::optional<std::size_t> first_collisions_;  ///< the simulator's count at the pass start
  std::size_t collisions_ = 0;
  std::optional<double> closest_;  ///< to an obstacle of the pass
  std::optional<double> past_;     ///< past the last obstacle's far edge, last frame
  bool rejoined_ = true;           ///< back on the path since the last obstacle passed
  std::optional<double> rejoin_;   ///< the longest way back (eval::RepeatSummary::rejoin_m)
  bool completed_ = false;
  std::string outcome_;
  runtime::SensorFaultCounts faults_;
};

class RepeatLogObserver final : public runtime::Observer {
 public:
  /// Throws std::runtime_error naming the file when it cannot be written.
  /// The log is written beside `file` and moved into place when the observer goes, if the
  /// pass logged a frame (io::OutputFile): a refused start leaves the last log as it was.
  RepeatLogObserver(const std::filesystem::path& file,
                    const std::vector<io::StampedPose>& teach_gt);
  ~RepeatLogObserver() override;
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;

 private:
  std::unique_ptr<io::OutputFile> csv_;
  eval::GroundTrack track_;
  TruthProjector projector_;
  std::size_t frames_ = 0;
};

}  // namespace vtr::observers
