#pragma once
// Observer of an open-loop repeat over a recording: per frame whether it localized and, with
// ground truth for both recordings, the localization error (dataset_passes.hpp), into the
// per-frame CSV log and eval::LocalizationSample's. A frame is counted and logged as what
// happened to it: processed by the pass, or skipped for a sensor fault (a row with the fault,
// no pose); frames after the pass ended are not the pass's and are only counted.
//
// The log is written to a temporary file beside its destination (io::OutputFile) and moved
// into place by commitLog(), or when the observer is destroyed after the pass began: a run
// refused at its start leaves the last good log as it was.
#include <filesystem>
#include <memory>
#include <vector>

#include "vtr/eval/localization_metrics.hpp"
#include "vtr/io/output_file.hpp"
#include "vtr/runtime/observer.hpp"
#include "vtr/sources/stamped_truth.hpp"

namespace vtr::observers {

class LocalizationObserver final : public runtime::Observer {
 public:
  /// teach_truth may be empty (no error measured). The log is written when a path is given;
  /// throws std::runtime_error naming it when it cannot be written. Frame k of the recording
  /// selection is dataset frame first + k * every.
  LocalizationObserver(const geometry::Transform& T_c_v, const sources::StampedTruth* teach_truth,
                       const std::filesystem::path& log, std::size_t first, std::size_t every);
  ~LocalizationObserver() override;
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  const std::vector<eval::LocalizationSample>& samples() const { return samples_; }
  std::size_t handoffs() const { return handoffs_; }
  std::size_t skippedFrames() const { return skipped_; }
  std::size_t framesAfterEnd() const { return after_end_; }
  /// Moves the log into place (once the pass has begun); throws naming it when it cannot.
  void commitLog();

 private:
  void logProcessed(const runtime::Snapshot& s, const eval::LocalizationSample& sample);
  void logSkipped(const runtime::Snapshot& s);
  void checkLog() const;

  geometry::Transform T_c_v_;
  const sources::StampedTruth* teach_truth_;
  std::unique_ptr<io::OutputFile> log_;
  std::size_t first_, every_;
  std::vector<eval::LocalizationSample> samples_;
  std::size_t handoffs_ = 0;
  std::size_t frame_ = 0;  ///< frames of the selection seen while the pass ran
  std::size_t skipped_ = 0, after_end_ = 0;
  bool began_ = false;  ///< the pass has run or skipped a frame: the log is its result
};

}  // namespace vtr::observers
