#include "vtr/passes/dataset_passes.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "vtr/io/ground_truth_frame.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/observers/localization_observer.hpp"
#include "vtr/observers/progress_observer.hpp"
#include "vtr/runtime/runtime.hpp"
#include "vtr/sources/pacer.hpp"

namespace vtr::passes {
namespace {

/// Camera looking straight ahead from the vehicle origin (x fwd = z_c, y left = -x_c, z up = -y_c).
geometry::Transform forwardMount() {
  geometry::Mat3 C_v_c;
  C_v_c << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return geometry::makeTransform(C_v_c, geometry::Vec3::Zero());
}

runtime::Config offline(runtime::Config config) {
  config.runtime.delivery = runtime::FrameDelivery::kEveryFrame;
  config.runtime.watchdog_s = 0.0;  // frames are read, not awaited
  config.runtime.command_timeout_s = 120.0;
  return config;
}

/// Frames first, first + every, ... of a recording of `size` frames; throws
/// std::invalid_argument naming the option when there are none.
std::size_t framesAfter(const io::StereoDataset& data, std::size_t first, std::size_t every,
                        const char* pass) {
  if (every == 0) throw std::invalid_argument(std::string(pass) + ": --every must be >= 1");
  const std::size_t size = data.size();
  if (first >= size)
    throw std::invalid_argument(std::string(pass) + ": --first " + std::to_string(first) +
                                " is past the end of " + data.name() + " (" + std::to_string(size) +
                                " frames)");
  return (size - first + every - 1) / every;
}

runtime::StereoInput inputOf(camera::StereoPair images) {
  runtime::StereoInput in;
  in.pair.left = std::move(images.left);
  in.pair.right = std::move(images.right);
  in.pair.stamp = images.stamp;
  return in;
}

/// The repeat recording's truth in the teach recording's world frame (teach: null for the
/// same recording); empty, with the reason in *note, when the two cannot be related.
sources::StampedTruth truthInTeachFrame(const io::StereoDataset& repeat,
                                        const io::StereoDataset* teach, std::string* note) {
  const std::optional<io::GroundTruth> truth = repeat.groundTruth();
  if (!teach || !truth) return sources::StampedTruth(repeat, truth);
  const std::optional<io::GroundTruth> reference = teach->groundTruth();
  if (!reference) return sources::StampedTruth(repeat, std::nullopt);
  std::string why;
  std::optional<io::GroundTruth> in_teach = io::inFrameOf(*truth, *reference, &why);
  if (!in_teach) *note = why;
  return sources::StampedTruth(repeat, in_teach);
}

/// A frame refused for its stamp is counted by the runtime, which stops the pass after too
/// many in a row (runtime/sensor_health.hpp).
void pushOrThrow(runtime::Runtime& rt, runtime::StereoInput input, std::size_t index) {
  const runtime::PushResult r = rt.push(std::move(input));
  if (r != runtime::PushResult::kAccepted && r != runtime::PushResult::kRejectedStamp)
    throw std::runtime_error("frame " + std::to_string(index) + " was not taken by the runtime");
}

}  // namespace

DatasetTeachResult teachDataset(const std::filesystem::path& dir, const std::filesystem::path& map,
                                const DatasetTeachOptions& o) {
  if (o.every == 0) throw std::invalid_argument("teach: --every must be >= 1");
  const auto dataset = io::openDataset(dir.string());
  DatasetTeachResult result;
  runtime::RuntimeSetup setup;
  setup.rig = dataset->rig();
  setup.config = offline(o.config);
  runtime::TeachRequest request;
  request.route = map.string();
  request.replace = o.replace;
  request.source = "dataset " + dir.string() + " (" + dataset->layout() + ")";
  if (const auto mount = dataset->T_v_c()) {
    setup.T_v_c = *mount;
  } else {
    setup.T_v_c = forwardMount();
    request.source += ", no camera mount: vehicle frame = forward-looking camera";
    result.note = dir.string() +
                  " gives no camera mount T_v_c; using the camera looking "
                  "straight ahead from the vehicle origin";
  }
  const std::size_t available = framesAfter(*dataset, o.first, o.every, "teach");
  if (o.first > 0 || o.every > 1)
    request.source +=
        ", frames " + std::to_string(o.first) + " + " + std::to_string(o.every) + " k";
  const std::size_t n = o.max_frames > 0 ? std::min(o.max_frames, available) : available;
  runtime::Runtime rt(std::move(setup));
  auto progress = std::make_shared<observers::ProgressObserver>(
      "teach", double(std::max<std::size_t>(n, 1)), observers::ProgressObserver::Unit::kFrames);
  if (o.progress) rt.addObserver(progress);
  sources::Pacer pacer(o.pace);
  if (const runtime::CommandResult r = rt.startTeach(request); !r)
    throw std::runtime_error(r.reason);
  for (std::size_t k = 0; k < n; ++k) {
    stopIfRequested(rt, o.stop);
    const std::size_t index = o.first + o.every * k;
    camera::StereoPair images = dataset->load(index);
    pacer.wait(images.stamp);
    stopIfRequested(rt, o.stop);
    pushOrThrow(rt, inputOf(std::move(images)), index);
    if (rt.mode() == runtime::Mode::kStopped) break;
  }
  rt.flush(120.0);
  stopIfRequested(rt, o.stop);
  if (rt.mode() != runtime::Mode::kTeaching)
    throw std::runtime_error("teach stopped: " + rt.latest()->stop_reason);
  const runtime::CommandResult ended = rt.endTeach();
  if (!ended || !ended.teach) throw std::runtime_error(ended.reason);
  if (o.progress) progress->done();
  result.summary = *ended.teach;
  return result;
}

LocalizeResult localizeDataset(const LocalizeOptions& o) {
  if (o.every == 0) throw std::invalid_argument("repeat: --every must be >= 1");
  if (!(o.gain > 0.0 && o.gain <= 4.0))
    throw std::invalid_argument("repeat: --gain must be in (0, 4], got " + std::to_string(o.gain));
  const auto data = io::openDataset(o.dataset.string());
  const auto teach_data = o.teach_dataset.empty() || o.teach_dataset == o.dataset
                              ? nullptr
                              : io::openDataset(o.teach_dataset.string());
  LocalizeResult result;
  const sources::StampedTruth teach_truth(teach_data ? *teach_data : *data);
  const sources::StampedTruth repeat_truth =
      truthInTeachFrame(*data, teach_data.get(), &result.truth_note);
  result.have_truth = !repeat_truth.empty() && !teach_truth.empty();
  const map::MapMetadata metadata = navigation::openRepeatStore(o.map).metadata();
  runtime::RuntimeSetup setup;
  setup.rig = data->rig();
  setup.T_v_c = metadata.T_v_c;
  setup.config = offline(o.config);
  navigation::RouteManagerConfig& route = setup.config.repeat.route;
  route.max_unlocalized_distance = route.max_lateral_error = route.max_heading_error = 1e9;
  setup.config.repeat.max_start_distance_m = 1e9;  // open loop: never stop, just localize
  sources::Pacer pacer(o.pace);
  runtime::Runtime rt(std::move(setup));
  const std::size_t n = framesAfter(*data, o.first, o.every, "repeat");
  auto observer = std::make_shared<observers::LocalizationObserver>(
      metadata.T_v_c.inverse(), result.have_truth ? &teach_truth : nullptr, o.log, o.first,
      o.every);
  rt.addObserver(observer);
  auto progress = std::make_shared<observers::ProgressObserver>(
      "localize", double(std::max<std::size_t>(n, 1)), observers::ProgressObserver::Unit::kFrames);
  if (o.progress) rt.addObserver(progress);
  runtime::RepeatRequest request;
  request.route = o.map.string();
  request.reverse = o.reverse;
  if (const runtime::CommandResult r = rt.startRepeat(request); !r)
    throw navigation::RepeatRefused(r.reason);
  for (std::size_t k = 0; k < n && rt.mode() == runtime::Mode::kRepeating; ++k) {
    stopIfRequested(rt, o.stop);
    const std::size_t index = o.first + o.every * k;
    camera::StereoPair images = data->load(index);
    pacer.wait(images.stamp);
    stopIfRequested(rt, o.stop);
    if (o.gain != 1.0) {
      images.left.convertTo(images.left, -1, o.gain);  // saturating, like a shorter exposure
      images.right.convertTo(images.right, -1, o.gain);
    }
    runtime::StereoInput input = inputOf(std::move(images));
    if (const auto T_w_c = repeat_truth.at(input.pair.stamp))
      input.truth = runtime::GroundTruth{*T_w_c * metadata.T_v_c.inverse(), *T_w_c};
    pushOrThrow(rt, std::move(input), index);
  }
  rt.flush(120.0);
  stopIfRequested(rt, o.stop);
  if (rt.mode() == runtime::Mode::kStopped)
    throw std::runtime_error("localization stopped: " + rt.latest()->stop_reason);
  if (o.progress) progress->done();
  result.summary = eval::summarizeLocalization(observer->samples());
  result.handoffs = observer->handoffs();
  return result;
}

}  // namespace vtr::passes
