#include "vtr/sources/pacer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

namespace vtr::sources {

Pacer::Pacer(double rate) : rate_(rate) {
  if (!std::isfinite(rate) || rate < 0.0)
    throw std::invalid_argument(
        "--pace must be a finite number >= 0 (a multiple of the camera "
        "rate, 0: as fast as possible), got " +
        std::to_string(rate));
}

Pacer::Clock::time_point Pacer::due(double stamp, Clock::time_point now) {
  if (!first_stamp_) {
    first_stamp_ = stamp;
    start_ = now;
  }
  const double after_s = std::max(0.0, (stamp - *first_stamp_) / rate_);
  return start_ + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(std::min(after_s, 1e9)));
}

void Pacer::wait(double stamp) {
  if (!pacing() || !std::isfinite(stamp)) return;
  std::this_thread::sleep_until(due(stamp, Clock::now()));
}

}  // namespace vtr::sources
