#pragma once
// Sums a pass up frame by frame into its PassSummary (pass_outcome.hpp), from what the
// pass reports (no ground truth): driven distance, localized fraction, the longest stretch
// on VO alone, the largest estimated lateral error, handoffs; for a teach its length and
// submaps.
#include <chrono>

#include "vtr/runtime/pass.hpp"
#include "vtr/runtime/pass_outcome.hpp"

namespace vtr::runtime {

class PassTally {
 public:
  explicit PassTally(PassKind kind = PassKind::kRepeat);
  void add(const PassFrame& frame, double stamp);
  PassSummary summary() const;

 private:
  PassKind kind_;
  std::chrono::steady_clock::time_point started_;
  PassSummary s_;
  double localized_m_ = 0.0;
};

}  // namespace vtr::runtime
