#include "vtr/observers/localization_observer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace vtr::observers {

LocalizationObserver::LocalizationObserver(const geometry::Transform& T_c_v,
                                           const sources::StampedTruth* teach_truth,
                                           const std::filesystem::path& log, std::size_t first,
                                           std::size_t every)
    : T_c_v_(T_c_v), teach_truth_(teach_truth), log_path_(log), first_(first), every_(every) {
  if (log.empty()) return;
  log_.open(log);
  if (!log_)
    throw std::runtime_error("cannot write log " + log.string() + ": " + std::strerror(errno));
  log_ << "frame,dataset_index,t,submap,localized,matches,inliers,quality,x_m,y_m,z_m,error_m,"
          "total_ms,reason\n";
}

void LocalizationObserver::onSnapshot(const runtime::SnapshotPtr& s) {
  if (!s->frame || !s->repeat) return;
  const navigation::RepeatFrame& r = *s->repeat;
  handoffs_ = r.handoffs;
  const geometry::Transform T_m_c = r.T_m_v * T_c_v_.inverse();
  eval::LocalizationSample sample{r.localized, std::nullopt, s->times.pipeline_ms};
  if (r.localized && s->truth && teach_truth_ && !teach_truth_->empty()) {
    const auto T_w_m = teach_truth_->at(r.submap_origin_stamp);
    if (T_w_m)
      sample.error_m =
          ((T_w_m->inverse() * s->truth->T_w_c).translation() - T_m_c.translation()).norm();
  }
  const std::size_t k = samples_.size();
  samples_.push_back(sample);
  if (!log_.is_open()) return;
  char line[512];
  std::snprintf(line, sizeof line, "%zu,%zu,%.6f,%lld,%d,%d,%d,%.3f,%.4f,%.4f,%.4f,", k,
                first_ + k * every_, s->stamp, static_cast<long long>(r.submap.value),
                r.localized ? 1 : 0, r.matches, r.inliers, r.quality, T_m_c.translation().x(),
                T_m_c.translation().y(), T_m_c.translation().z());
  log_ << line << (sample.error_m ? std::to_string(*sample.error_m) : "") << ","
       << s->times.pipeline_ms << ",\"" << r.localization_reason << "\"\n";
  if (!log_) throw std::runtime_error("cannot write log " + log_path_.string() + " (disk full?)");
}

}  // namespace vtr::observers
