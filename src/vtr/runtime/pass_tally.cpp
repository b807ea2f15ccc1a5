#include "vtr/runtime/pass_tally.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::runtime {

PassTally::PassTally(PassKind kind) : kind_(kind), started_(std::chrono::steady_clock::now()) {}

void PassTally::add(const PassFrame& frame, double stamp) {
  if (s_.frames++ == 0) s_.first_stamp = stamp;
  s_.last_stamp = stamp;
  if (frame.teach) {
    s_.distance_m = frame.teach->length_m;
    s_.submaps = frame.teach->submaps_written;
  }
  if (!frame.repeat) return;
  const navigation::RepeatFrame& r = *frame.repeat;
  s_.route_distance_m = r.route_distance;
  s_.route_length_m = r.route_distance + r.route_to_go;
  s_.handoffs = r.handoffs;
  s_.experiences_stored = r.experiences_stored;
  if (r.starting) return;
  s_.distance_m += r.distance_step;
  if (r.localized) localized_m_ += r.distance_step;
  s_.longest_dropout_m = std::max(s_.longest_dropout_m, r.unlocalized_distance);
  if (std::isfinite(r.lateral_error))
    s_.max_lateral_error_m = std::max(s_.max_lateral_error_m, std::abs(r.lateral_error));
}

PassSummary PassTally::summary() const {
  PassSummary out = s_;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (kind_ == PassKind::kRepeat)
    out.localized_fraction = s_.distance_m > 0.0 ? localized_m_ / s_.distance_m : 0.0;
  return out;
}

}  // namespace vtr::runtime
