#include "vtr/sources/recording_source.hpp"

#include <stdexcept>
#include <string>

namespace vtr::sources {
namespace {

std::size_t framesSelected(const io::StereoDataset& data, const RecordingConfig& c) {
  if (c.every == 0) throw std::invalid_argument("--every must be >= 1");
  if (!(c.gain > 0.0 && c.gain <= 4.0))
    throw std::invalid_argument("--gain must be in (0, 4], got " + std::to_string(c.gain));
  const std::size_t size = data.size();
  if (c.first >= size)
    throw std::invalid_argument("--first " + std::to_string(c.first) + " is past the end of " +
                                data.name() + " (" + std::to_string(size) + " frames)");
  const std::size_t n = (size - c.first + c.every - 1) / c.every;
  return c.max_frames > 0 ? std::min(n, c.max_frames) : n;
}

}  // namespace

RecordingSource::RecordingSource(std::shared_ptr<const io::StereoDataset> data,
                                 RecordingConfig config)
    : data_(std::move(data)), config_(std::move(config)), pacer_(config_.pace) {
  count_ = framesSelected(*data_, config_);
}

std::string RecordingSource::describe() const { return "recording " + data_->name(); }

std::size_t RecordingSource::delivered() const {
  const std::lock_guard lock(mutex_);
  return next_;
}

void RecordingSource::interrupt() {
  const std::lock_guard lock(mutex_);
  interrupted_ = true;
}

std::optional<runtime::StereoInput> RecordingSource::next() {
  std::size_t k = 0;
  {
    const std::lock_guard lock(mutex_);
    if (interrupted_ || next_ >= count_) return std::nullopt;
    k = next_;
  }
  runtime::StereoInput input;
  input.pair = data_->load(indexOf(k));
  pacer_.wait(input.pair.stamp);
  if (config_.gain != 1.0) {  // saturating, like a shorter exposure
    input.pair.left.convertTo(input.pair.left, -1, config_.gain);
    input.pair.right.convertTo(input.pair.right, -1, config_.gain);
  }
  if (config_.truth)
    if (const auto T_w_c = config_.truth->at(input.pair.stamp))
      input.truth = runtime::GroundTruth{*T_w_c * config_.T_v_c.inverse(), *T_w_c, 0, std::nullopt,
                                         std::nullopt};
  const std::lock_guard lock(mutex_);
  ++next_;
  return input;
}

}  // namespace vtr::sources
