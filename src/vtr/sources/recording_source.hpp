#pragma once
// A recorded stereo sequence as a session's camera (session/frame_source.hpp): frames first,
// first + every, ... of the recording, at their camera's rate or a multiple of it (pace 1:
// as the live camera delivered them; 0: as fast as they are taken), brightness scaled by
// `gain` (a shorter exposure), and the ground truth of each frame when the recording has it.
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>

#include "vtr/io/stereo_dataset.hpp"
#include "vtr/session/frame_source.hpp"
#include "vtr/sources/pacer.hpp"
#include "vtr/sources/stamped_truth.hpp"

namespace vtr::sources {

struct RecordingConfig {
  std::size_t first = 0, every = 1;  ///< frames first, first + every, ...
  std::size_t max_frames = 0;        ///< 0: to the end
  double pace = 0.0;                 ///< multiple of the camera rate (1: real time), 0: at once
  double gain = 1.0;                 ///< brightness factor of both images, (0, 4]
  /// The truth of each frame, T_w_c (with the mount, T_w_v too); none: no truth.
  std::optional<StampedTruth> truth;
  geometry::Transform T_v_c = geometry::Transform::Identity();  ///< for T_w_v of the truth
};

class RecordingSource final : public session::FrameSource {
 public:
  /// Throws std::invalid_argument naming the option when it selects no frame or is nonsense.
  RecordingSource(std::shared_ptr<const io::StereoDataset> data, RecordingConfig config);

  std::string describe() const override;
  camera::StereoRig rig() const override { return data_->rig(); }
  std::optional<geometry::Transform> mount() const override { return data_->T_v_c(); }
  std::optional<runtime::StereoInput> next() override;
  void interrupt() override;

  /// Frames the configuration selects.
  std::size_t frames() const { return count_; }
  /// Dataset index of the k-th frame handed out.
  std::size_t indexOf(std::size_t k) const { return config_.first + config_.every * k; }
  /// Frames handed out so far.
  std::size_t delivered() const;

 private:
  std::shared_ptr<const io::StereoDataset> data_;
  RecordingConfig config_;
  std::size_t count_ = 0;
  Pacer pacer_;
  mutable std::mutex mutex_;
  std::size_t next_ = 0;
  bool interrupted_ = false;
};

}  // namespace vtr::sources
