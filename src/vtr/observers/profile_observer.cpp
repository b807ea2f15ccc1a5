#include "vtr/observers/profile_observer.hpp"

#include <cmath>
#include <stdexcept>

#include "vtr/observers/resident_memory.hpp"

namespace vtr::observers {

ProfileObserver::ProfileObserver(std::string name, ProfileConfig config, MemoryProbe memory)
    : config_(config), memory_(memory ? std::move(memory) : MemoryProbe(residentMb)) {
  if (!(config_.every_m > 0.0) || !std::isfinite(config_.every_m))
    throw std::invalid_argument("profile: every_m must be > 0, got " +
                                std::to_string(config_.every_m));
  profile_.name = std::move(name);
}

void ProfileObserver::onSnapshot(const runtime::SnapshotPtr& snapshot) {
  const runtime::Snapshot& s = *snapshot;
  if (!s.frame) return;
  const std::lock_guard lock(mutex_);
  advance(s);
  if (!s.processed) return;
  ++frames_;
  cost_ms_ += s.times.pipeline_ms;
  ++cost_frames_;
  if (s.teach) submaps_ = s.teach->submaps_written;
  if (s.repeat) {
    submaps_ = s.repeat->handoffs + 1;
    handoff_waits_ += s.repeat->handoff_waited;
  }
  if (distance_m_ < next_sample_m_) return;
  profile_.samples.push_back(sampleNow());
  cost_ms_ = 0.0;
  cost_frames_ = 0;
  while (next_sample_m_ <= distance_m_) next_sample_m_ += config_.every_m;
}

void ProfileObserver::advance(const runtime::Snapshot& s) {
  if (s.truth) {
    const geometry::Vec3 p = s.truth->T_w_v.translation();
    if (last_position_) distance_m_ += (p - *last_position_).norm();
    last_position_ = p;
  } else if (s.repeat) {
    distance_m_ += s.repeat->distance_step;
  } else if (s.teach) {
    distance_m_ = s.teach->length_m;
  }
}

eval::ProfileSample ProfileObserver::sampleNow() const {
  eval::ProfileSample sample;
  sample.distance_m = distance_m_;
  sample.rss_mb = memory_().value_or(0.0);
  sample.ms_per_frame = cost_frames_ > 0 ? cost_ms_ / double(cost_frames_) : 0.0;
  sample.frames = frames_;
  sample.submaps = submaps_;
  sample.handoff_waits = handoff_waits_;
  return sample;
}

bool ProfileObserver::pastLastSample() const {
  return cost_frames_ > 0 &&
         (profile_.samples.empty() || distance_m_ > profile_.samples.back().distance_m);
}

void ProfileObserver::onOutcome(const runtime::PassOutcome& /*outcome*/) {
  const std::lock_guard lock(mutex_);
  if (!pastLastSample()) return;
  profile_.samples.push_back(sampleNow());
  cost_ms_ = 0.0;
  cost_frames_ = 0;
}

eval::PassProfile ProfileObserver::profile() const {
  const std::lock_guard lock(mutex_);
  eval::PassProfile out = profile_;
  if (pastLastSample()) out.samples.push_back(sampleNow());
  return out;
}

}  // namespace vtr::observers
