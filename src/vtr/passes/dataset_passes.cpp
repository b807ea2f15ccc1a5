#include "vtr/passes/dataset_passes.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "vtr/io/ground_truth_frame.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/observers/localization_observer.hpp"
#include "vtr/observers/progress_observer.hpp"
#include "vtr/passes/pass_script.hpp"
#include "vtr/runtime/route_name.hpp"
#include "vtr/session/session.hpp"
#include "vtr/sources/recording_source.hpp"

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

/// A recording with the options' frame selection; throws std::invalid_argument naming the
/// option (and the pass) when it selects nothing.
std::shared_ptr<sources::RecordingSource> recording(std::shared_ptr<const io::StereoDataset> data,
                                                    sources::RecordingConfig config,
                                                    const char* pass) {
  try {
    return std::make_shared<sources::RecordingSource>(std::move(data), std::move(config));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(pass) + ": " + e.what());
  }
}

std::unique_ptr<session::Session> scriptedSession(std::shared_ptr<sources::RecordingSource> source,
                                                  const std::filesystem::path& maps,
                                                  runtime::Config config,
                                                  const geometry::Transform& T_v_c) {
  session::SessionSetup setup;
  setup.maps = maps;
  setup.config = offline(std::move(config));
  setup.T_v_c = T_v_c;
  setup.start_running = false;
  return std::make_unique<session::Session>(std::move(source), std::move(setup));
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

}  // namespace

DatasetTeachResult teachDataset(const std::filesystem::path& dir, const std::filesystem::path& map,
                                const DatasetTeachOptions& o) {
  if (o.every == 0) throw std::invalid_argument("teach: --every must be >= 1");
  runtime::locateRoute(map);  // a bad route name before a dataset that takes time to open
  return teachDataset(io::openDataset(dir.string()), dir.string(), map, o);
}

DatasetTeachResult teachDataset(std::shared_ptr<const io::StereoDataset> dataset,
                                const std::string& where, const std::filesystem::path& map,
                                const DatasetTeachOptions& o) {
  if (o.every == 0) throw std::invalid_argument("teach: --every must be >= 1");
  const runtime::RouteLocation route = runtime::locateRoute(map);
  DatasetTeachResult result;
  runtime::TeachRequest request;
  request.route = route.name;
  request.replace = o.replace;
  request.source = "dataset " + where + " (" + dataset->layout() + ")";
  if (!dataset->T_v_c()) {
    request.source += ", no camera mount: vehicle frame = forward-looking camera";
    result.note = where +
                  " gives no camera mount T_v_c; using the camera looking "
                  "straight ahead from the vehicle origin";
  }
  sources::RecordingConfig rc;
  rc.first = o.first;
  rc.every = o.every;
  rc.max_frames = o.max_frames;
  rc.pace = o.pace;
  const auto source = recording(dataset, rc, "teach");
  if (o.first > 0 || o.every > 1)
    request.source +=
        ", frames " + std::to_string(o.first) + " + " + std::to_string(o.every) + " k";
  const std::size_t n = source->frames();
  const auto session = scriptedSession(source, route.maps, o.config, forwardMount());
  runtime::Runtime& rt = session->runtime();
  auto progress = std::make_shared<observers::ProgressObserver>(
      "teach", double(std::max<std::size_t>(n, 1)), observers::ProgressObserver::Unit::kFrames);
  if (o.progress) rt.addObserver(progress);
  if (const runtime::CommandResult r = rt.startTeach(request); !r)
    throw std::runtime_error(r.reason);
  stopIfRequested(rt, o.stop);
  runPass(*session, o.stop,
          [](const runtime::Snapshot& s) { return s.mode != runtime::Mode::kStopped; });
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

namespace {

void checkLocalizeOptions(const LocalizeOptions& o) {
  if (o.every == 0) throw std::invalid_argument("repeat: --every must be >= 1");
  if (!(o.gain > 0.0 && o.gain <= 4.0))
    throw std::invalid_argument("repeat: --gain must be in (0, 4], got " + std::to_string(o.gain));
}

/// The recording ended before the route did: the pass ends there, stopped for that reason,
/// and the map stores it with the figures it reached (not as a shutdown with none).
void endAtRecordingEnd(runtime::Runtime& rt) {
  double at = 0.0, length = 0.0;
  if (const runtime::SnapshotPtr s = rt.latest(); s->repeat) {
    at = s->repeat->route_distance;
    length = at + s->repeat->route_to_go;
  }
  char why[160];
  std::snprintf(why, sizeof why,
                "the recording ended %.1f m before the route's end (at %.1f m of %.1f m)",
                std::max(0.0, length - at), at, length);
  rt.stop(why, runtime::StopCode::kSourceEnded);
}

}  // namespace

LocalizeResult localizeDataset(const LocalizeOptions& o) {
  checkLocalizeOptions(o);
  runtime::locateRoute(o.map);  // a bad route name before datasets that take time to open
  std::shared_ptr<const io::StereoDataset> data = io::openDataset(o.dataset.string());
  std::shared_ptr<const io::StereoDataset> teach =
      o.teach_dataset.empty() || o.teach_dataset == o.dataset
          ? nullptr
          : io::openDataset(o.teach_dataset.string());
  return localizeDataset(o, std::move(data), std::move(teach));
}

LocalizeResult localizeDataset(const LocalizeOptions& o,
                               std::shared_ptr<const io::StereoDataset> data,
                               std::shared_ptr<const io::StereoDataset> teach_data) {
  checkLocalizeOptions(o);
  const runtime::RouteLocation route = runtime::locateRoute(o.map);
  LocalizeResult result;
  const sources::StampedTruth teach_truth(teach_data ? *teach_data : *data);
  sources::StampedTruth repeat_truth =
      truthInTeachFrame(*data, teach_data.get(), &result.truth_note);
  result.have_truth = !repeat_truth.empty() && !teach_truth.empty();
  const map::MapMetadata metadata = navigation::openRepeatStore(o.map).metadata();
  runtime::Config config = o.config;
  navigation::RouteManagerConfig& limits = config.repeat.route;
  limits.max_unlocalized_distance = limits.max_lateral_error = limits.max_heading_error = 1e9;
  config.repeat.max_start_distance_m = 1e9;  // open loop: never stop, just localize
  sources::RecordingConfig rc;
  rc.first = o.first;
  rc.every = o.every;
  rc.pace = o.pace;
  rc.gain = o.gain;
  rc.truth = std::move(repeat_truth);
  rc.T_v_c = metadata.T_v_c;
  const auto source = recording(data, rc, "repeat");
  const auto session = scriptedSession(source, route.maps, config, metadata.T_v_c);
  runtime::Runtime& rt = session->runtime();
  const std::size_t n = source->frames();
  auto observer = std::make_shared<observers::LocalizationObserver>(
      metadata.T_v_c.inverse(), result.have_truth ? &teach_truth : nullptr, o.log, o.first,
      o.every);
  rt.addObserver(observer);
  auto progress = std::make_shared<observers::ProgressObserver>(
      "localize", double(std::max<std::size_t>(n, 1)), observers::ProgressObserver::Unit::kFrames);
  if (o.progress) rt.addObserver(progress);
  runtime::RepeatRequest request;
  request.route = route.name;
  request.reverse = o.reverse;
  if (const runtime::CommandResult r = rt.startRepeat(request); !r)
    throw navigation::RepeatRefused(r.reason);
  runPass(*session, o.stop,
          [](const runtime::Snapshot& s) { return s.mode == runtime::Mode::kRepeating; });
  rt.flush(120.0);
  stopIfRequested(rt, o.stop);
  if (rt.mode() == runtime::Mode::kRepeating) endAtRecordingEnd(rt);
  rt.flush(120.0);
  observer->commitLog();  // the pass ran: its log replaces the last one, however it ended
  const runtime::SnapshotPtr last = rt.latest();
  if (last->last_outcome) result.outcome = *last->last_outcome;
  if (rt.mode() == runtime::Mode::kStopped &&
      result.outcome.code != runtime::StopCode::kSourceEnded)
    throw std::runtime_error("localization stopped: " + last->stop_reason);
  if (o.progress) progress->done();
  result.summary = eval::summarizeLocalization(observer->samples());
  result.handoffs = observer->handoffs();
  result.selected = n;
  result.skipped_frames = observer->skippedFrames();
  result.after_end = n - std::min(n, result.summary.frames + result.skipped_frames);
  result.faults = last->faults;
  return result;
}

}  // namespace vtr::passes
