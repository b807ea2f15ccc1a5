#pragma once
// Ground-truth tracks of passes for metrics and figures: a recorder observer that keeps the
// truth each frame carried (the simulator's T_w_v), and conversions to the eval types.
#include <mutex>
#include <string>
#include <vector>

#include "vtr/eval/pass_track.hpp"
#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/io/trajectory_io.hpp"
#include "vtr/runtime/observer.hpp"

namespace vtr::observers {

/// The ground-truth track of a pass (positions, distance, pitch, roll) for the figures.
eval::PassTrack passTrack(const std::string& name, const std::vector<io::StampedPose>& gt);
/// The teach track in the plane, for signed lateral errors. Throws std::invalid_argument
/// with fewer than 2 distinct positions.
eval::GroundTrack groundTrack(const std::vector<io::StampedPose>& gt);

/// Keeps T_w_v of every processed frame that carried ground truth.
class TruthRecorder final : public runtime::Observer {
 public:
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  std::vector<io::StampedPose> track() const;

 private:
  mutable std::mutex mutex_;
  std::vector<io::StampedPose> track_;
};

}  // namespace vtr::observers
