#pragma once
// The progress line of a pass as an observer of the runtime (runtime/observer.hpp): metres
// along the route (repeat) or taught (teach), or frames, against a total, with the submap,
// the estimated lateral error and whether the frame localized.
#include <memory>
#include <string>

#include "vtr/observers/progress_line.hpp"
#include "vtr/runtime/observer.hpp"

namespace vtr::observers {

class ProgressObserver final : public runtime::Observer {
 public:
  enum class Unit { kMetres, kFrames };
  /// total: route length (repeat) or the length to teach, in metres; or a frame count.
  ProgressObserver(std::string label, double total, Unit unit = Unit::kMetres);
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  /// Prints the final line (100 %).
  void done(const std::string& extra = "done");

 private:
  ProgressLine line_;
  std::size_t total_;
  Unit unit_;
  std::size_t frames_ = 0;
};

}  // namespace vtr::observers
