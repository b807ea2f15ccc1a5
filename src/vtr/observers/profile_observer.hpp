#pragma once
// ProfileObserver: samples a pass every few metres for the long run (`vtr demo --long`):
// resident memory of the process, the mean processing cost per frame since the last sample,
// submaps written (teach) or loaded (repeat) and handoffs that waited for a preload. Distance
// is ground truth when frames carry it (the simulator), else the pass's own odometry. The
// paper's claim it checks: none of these grows with the length of the route but the submap
// count.
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "vtr/eval/pass_profile.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/runtime/observer.hpp"

namespace vtr::observers {

struct ProfileConfig {
  double every_m = 10.0;  ///< distance between samples, > 0
};

class ProfileObserver final : public runtime::Observer {
 public:
  using MemoryProbe = std::function<std::optional<double>()>;
  /// `memory` reads the resident MB (residentMb() by default; a fake in tests).
  /// Throws std::invalid_argument for every_m <= 0.
  explicit ProfileObserver(std::string name, ProfileConfig config = {},
                           MemoryProbe memory = nullptr);
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  /// The pass ended: samples its last frame (memory read now, while the pass's state lives).
  void onOutcome(const runtime::PassOutcome& outcome) override;
  /// The samples so far: one at the first processed frame, one every every_m, and one at the
  /// end of the pass when its last frame is past the last sample (before the pass has ended:
  /// the last frame so far, memory read now).
  eval::PassProfile profile() const;

 private:
  void advance(const runtime::Snapshot& s);
  eval::ProfileSample sampleNow() const;
  bool pastLastSample() const;

  ProfileConfig config_;
  MemoryProbe memory_;
  mutable std::mutex mutex_;
  eval::PassProfile profile_;
  std::optional<geometry::Vec3> last_position_;
  double distance_m_ = 0.0;
  double next_sample_m_ = 0.0;
  double cost_ms_ = 0.0;  ///< processing time of the frames since the last sample
  std::size_t cost_frames_ = 0;
  std::size_t frames_ = 0, submaps_ = 0, handoff_waits_ = 0;
};

}  // namespace vtr::observers
