#pragma once
// Observer of an open-loop repeat over a recording: per frame whether it localized and, with
// ground truth for both recordings, the localization error (dataset_driver.hpp), into the
// per-frame CSV log and eval::LocalizationSample's.
#include <filesystem>
#include <fstream>
#include <vector>

#include "vtr/eval/localization_metrics.hpp"
#include "vtr/runtime/observer.hpp"
#include "vtr/sources/stamped_truth.hpp"

namespace vtr::observers {

class LocalizationObserver final : public runtime::Observer {
 public:
  /// teach_truth may be empty (no error measured). The log is written when a path is given;
  /// throws std::runtime_error naming it when it cannot be written. Frame k of the pass is
  /// dataset frame first + k * every.
  LocalizationObserver(const geometry::Transform& T_c_v, const sources::StampedTruth* teach_truth,
                       const std::filesystem::path& log, std::size_t first, std::size_t every);
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  const std::vector<eval::LocalizationSample>& samples() const { return samples_; }
  std::size_t handoffs() const { return handoffs_; }

 private:
  geometry::Transform T_c_v_;
  const sources::StampedTruth* teach_truth_;
  std::filesystem::path log_path_;
  std::ofstream log_;
  std::size_t first_, every_;
  std::vector<eval::LocalizationSample> samples_;
  std::size_t handoffs_ = 0;
};

}  // namespace vtr::observers
