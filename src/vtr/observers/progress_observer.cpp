#include "vtr/observers/progress_observer.hpp"

#include <algorithm>
#include <cstdio>

namespace vtr::observers {

ProgressObserver::ProgressObserver(std::string label, double total, Unit unit)
    : line_(std::move(label), static_cast<std::size_t>(std::max(total, 1.0) + 0.5)),
      total_(static_cast<std::size_t>(std::max(total, 1.0) + 0.5)),
      unit_(unit) {}

void ProgressObserver::onSnapshot(const runtime::SnapshotPtr& s) {
  if (!s->frame) return;
  char extra[160];
  double metres = 0.0;
  if (s->repeat) {
    const navigation::RepeatFrame& r = *s->repeat;
    metres = r.route_distance;
    std::snprintf(extra, sizeof extra, "submap %lld, lat %+.2f m, %s",
                  static_cast<long long>(r.submap.value), r.lateral_error,
                  r.starting    ? "starting"
                  : r.localized ? "localized"
                                : "VO only");
  } else if (s->teach) {
    metres = s->teach->length_m;
    std::snprintf(extra, sizeof extra, "%.1f m, %zu submaps", s->teach->length_m,
                  s->teach->submaps_written);
  } else {
    return;
  }
  ++frames_;
  const auto done =
      unit_ == Unit::kFrames ? frames_ : static_cast<std::size_t>(std::max(0.0, metres));
  line_.update(std::min(done, total_ > 0 ? total_ - 1 : 0), extra);
}

void ProgressObserver::done(const std::string& extra) { line_.update(total_, extra); }

}  // namespace vtr::observers
