#include "vtr/observers/localization_observer.hpp"

#include <cstdio>
#include <stdexcept>

namespace vtr::observers {

LocalizationObserver::LocalizationObserver(const geometry::Transform& T_c_v,
                                           const sources::StampedTruth* teach_truth,
                                           const std::filesystem::path& log, std::size_t first,
                                           std::size_t every)
    : T_c_v_(T_c_v), teach_truth_(teach_truth), first_(first), every_(every) {
  if (log.empty()) return;
  log_ = std::make_unique<io::OutputFile>(log);
  log_->stream() << "frame,dataset_index,t,submap,localized,matches,inliers,quality,x_m,y_m,z_m,"
                    "error_m,total_ms,reason,status\n";
}

LocalizationObserver::~LocalizationObserver() {
  try {
    if (began_) commitLog();
  } catch (...) {  // a destructor must not throw: the old log stays, the temporary goes
  }
}

void LocalizationObserver::commitLog() {
  if (log_ && began_) log_->commit();
}

void LocalizationObserver::checkLog() const {
  if (log_) log_->checkWritten();
}

void LocalizationObserver::onSnapshot(const runtime::SnapshotPtr& snapshot) {
  const runtime::Snapshot& s = *snapshot;
  if (!s.frame) return;
  const bool running = s.mode == runtime::Mode::kRepeating || s.mode == runtime::Mode::kPaused;
  if (s.processed && s.repeat) {  // run by the pass (also the frame that ended it)
    began_ = true;
    const navigation::RepeatFrame& r = *s.repeat;
    handoffs_ = r.handoffs;
    eval::LocalizationSample sample{r.localized, std::nullopt, s.times.pipeline_ms};
    const geometry::Transform T_m_c = r.T_m_v * T_c_v_.inverse();
    if (r.localized && s.truth && teach_truth_ && !teach_truth_->empty()) {
      const auto T_w_m = teach_truth_->at(r.submap_origin_stamp);
      if (T_w_m)
        sample.error_m =
            ((T_w_m->inverse() * s.truth->T_w_c).translation() - T_m_c.translation()).norm();
    }
    samples_.push_back(sample);
    logProcessed(s, sample);
  } else if (running && !s.frame_fault.empty()) {
    began_ = true;
    ++skipped_;
    logSkipped(s);
  } else if (began_ && !running) {
    ++after_end_;  // the pass has ended: not its frame
  } else {
    return;  // before the pass began (not expected from a scripted session)
  }
  ++frame_;
}

void LocalizationObserver::logProcessed(const runtime::Snapshot& s,
                                        const eval::LocalizationSample& sample) {
  if (!log_) return;
  const navigation::RepeatFrame& r = *s.repeat;
  const geometry::Transform T_m_c = r.T_m_v * T_c_v_.inverse();
  char line[512];
  std::snprintf(line, sizeof line, "%zu,%zu,%.6f,%lld,%d,%d,%d,%.3f,%.4f,%.4f,%.4f,", frame_,
                first_ + frame_ * every_, s.stamp, static_cast<long long>(r.submap.value),
                r.localized ? 1 : 0, r.matches, r.inliers, r.quality, T_m_c.translation().x(),
                T_m_c.translation().y(), T_m_c.translation().z());
  log_->stream() << line << (sample.error_m ? std::to_string(*sample.error_m) : "") << ","
                 << s.times.pipeline_ms << ",\"" << r.localization_reason << "\",processed\n";
  checkLog();
}

void LocalizationObserver::logSkipped(const runtime::Snapshot& s) {
  if (!log_) return;
  char line[160];
  std::snprintf(line, sizeof line, "%zu,%zu,%.6f,,,,,,,,,,,", frame_, first_ + frame_ * every_,
                s.stamp);
  log_->stream() << line << "\"" << s.frame_fault << "\",skipped_fault\n";
  checkLog();
}

}  // namespace vtr::observers
