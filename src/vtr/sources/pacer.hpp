#pragma once
// Plays a recording back at its camera's rate (or a multiple of it), as a live camera would
// deliver its frames: frame k is handed over no earlier than (stamp_k - stamp_0) / rate after
// the first. Rate 0 plays as fast as the pipeline takes the frames.

#include <chrono>
#include <optional>

namespace vtr::sources {

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;

  /// rate: multiple of the camera rate (1: real time), 0: no pacing. Throws
  /// std::invalid_argument for a negative or non-finite rate, naming the option.
  explicit Pacer(double rate);

  /// When the frame stamped `stamp` (s) is due, the first frame being due at `now`. A stamp
  /// before the first one is due at once.
  Clock::time_point due(double stamp, Clock::time_point now);

  /// Waits until the frame stamped `stamp` is due (returns at once without pacing).
  void wait(double stamp);

  bool pacing() const { return rate_ > 0.0; }

 private:
  double rate_;
  std::optional<double> first_stamp_;
  Clock::time_point start_{};
};

}  // namespace vtr::sources
