// The teach and repeat passes of pass.hpp on the navigation pipelines.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <unordered_set>

#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/runtime/pass.hpp"

namespace vtr::runtime {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

/// Which of a frame's features continue a VO track of the frame before: the teach view's
/// matched features.
class TrackContinuity {
 public:
  std::vector<localization::MatchedFeature> features(const navigation::TrackedFrame& t) {
    const auto& ids = t.estimate.track_ids;
    std::vector<localization::MatchedFeature> out;
    std::unordered_set<std::uint64_t> now;
    out.reserve(t.frame.features.size());
    for (std::size_t i = 0; i < t.frame.features.size(); ++i) {
      const camera::StereoObservation& obs = t.frame.features[i].obs;
      const bool tracked = i < ids.size() && previous_.contains(ids[i].value);
      out.push_back({static_cast<float>(obs.u), static_cast<float>(obs.v), tracked});
      if (i < ids.size()) now.insert(ids[i].value);
    }
    previous_ = std::move(now);
    return out;
  }

 private:
  std::unordered_set<std::uint64_t> previous_;
};

class TeachPass final : public Pass {
 public:
  TeachPass(const std::filesystem::path& store, map::MapMetadata metadata, const Config& config,
            bool replace)
      : front_(metadata.rig, config.front_end),
        T_v_c_(metadata.T_v_c),
        T_c_v_(metadata.T_v_c.inverse()),
        teach_(store, metadata, config.teach, replace) {}

  PassFrame process(const StereoInput& input, double) override {
    const navigation::TrackedFrame tracked =
        front_.process(input.pair.left, input.pair.right, input.pair.stamp);
    PassFrame out;
    out.times.extract_ms = tracked.extract_ms;
    out.times.odometry_ms = tracked.odometry_ms;
    auto frame = std::make_shared<navigation::TeachFrame>();
    const auto start = Clock::now();
    if (!hold_) frame->submap_written = teach_.process(tracked);
    out.times.teach_ms = msSince(start);
    out.times.pipeline_ms = out.times.extract_ms + out.times.odometry_ms + out.times.teach_ms;
    frame->index = frames_++;
    frame->timestamp = input.pair.stamp;
    frame->submaps_written = teach_.submapsWritten();
    frame->length_m = teach_.lengthM();
    frame->tracked = tracked.estimate.status != odometry::TrackingStatus::kPredicted;
    frame->vo_matches = tracked.estimate.matches;
    frame->vo_inliers = tracked.estimate.inliers;
    frame->T_v0_v = T_v_c_ * tracked.estimate.T_o_c * T_c_v_;
    frame->features = tracks_.features(tracked);
    out.teach = std::move(frame);
    return out;
  }
  void setHold(bool hold) override { hold_ = hold; }
  void stop(const std::string&) override { teach_.abandon(false); }
  std::string finish(std::optional<navigation::TeachSummary>& summary) override {
    summary = teach_.finish();
    return "route saved: " + std::to_string(summary->submaps) + " submaps, " +
           std::to_string(static_cast<int>(summary->length_m + 0.5)) + " m";
  }
  std::string abandon(bool discard) override {
    const std::size_t kept = teach_.submapsWritten();
    const bool replacing = teach_.replacing();
    teach_.abandon(discard);
    if (replacing) return "teach cancelled, the route was not replaced (kept as it was)";
    return discard ? "teach cancelled, route discarded"
                   : "teach cancelled, " + std::to_string(kept) +
                         " finished submaps kept (route marked unfinished)";
  }

 private:
  navigation::FrontEnd front_;
  geometry::Transform T_v_c_, T_c_v_;
  navigation::TeachPipeline teach_;
  TrackContinuity tracks_;
  std::size_t frames_ = 0;
  bool hold_ = false;
};

bool recording(const RepeatRequest& request, const Config& config) {
  return request.record_experience && config.repeat.experiences.record;
}

navigation::RepeatConfig withRecording(navigation::RepeatConfig config, bool record) {
  config.experiences.record = record;
  return config;
}

class RepeatPass final : public Pass {
 public:
  RepeatPass(const std::filesystem::path& store, const camera::StereoRig& rig,
             const RepeatRequest& request, const Config& config, navigation::Executor preload)
      : front_(rig, config.front_end),
        repeat_(navigation::openRepeatStore(store, recording(request, config),
                                            {config.repeat.experiences.max_per_submap}),
                rig, request.reverse ? control::Direction::kReverse : control::Direction::kForward,
                withRecording(config.repeat, recording(request, config)), request.start, nullptr,
                std::move(preload)) {
    repeat_.describePass(request.label, request.changes);
  }

  PassFrame process(const StereoInput& input, double dt) override {
    const std::optional<odometry::MotionPrior> prior = repeat_.motionPrior(dt);
    const navigation::TrackedFrame tracked = front_.process(
        input.pair.left, input.pair.right, input.pair.stamp, prior ? &*prior : nullptr);
    auto f = std::make_shared<navigation::RepeatFrame>(repeat_.process(tracked, dt));
    PassFrame out;
    out.sends_command = true;
    out.command = f->command;
    out.times.extract_ms = f->times.extract_ms;
    out.times.odometry_ms = f->times.odometry_ms;
    out.times.localize_ms = f->times.localize_ms;
    out.times.control_ms = f->times.control_ms;
    out.times.pipeline_ms = f->times.total_ms;
    if (f->state == navigation::RouteState::kComplete) out.end = PassFrame::End::kComplete;
    if (f->state == navigation::RouteState::kStopped) {
      out.end = PassFrame::End::kStopped;
      out.stop_code = stopCodeOf(f->stop_reason);
      out.stop_reason = std::string(navigation::toString(f->stop_reason)) + ": " + f->message;
    }
    if (f->turn_back) {
      out.turn_back = true;
      char why[160];
      std::snprintf(why, sizeof why,
                    "returning home: an obstacle %.2f m ahead stayed in the way for %.0f s",
                    f->obstacle.distance_m.value_or(0.0), f->obstacle.stopped_s);
      out.turn_back_reason = why;
    }
    out.repeat = std::move(f);
    return out;
  }
  void setHold(bool hold) override { repeat_.setHold(hold); }
  void stop(const std::string& why) override { repeat_.stop(why); }
  std::string finish(std::optional<navigation::TeachSummary>&) override { return {}; }
  std::string abandon(bool) override { return {}; }
  std::vector<std::string> storeErrors() const override {
    return repeat_.experienceReport().errors;
  }

 private:
  navigation::FrontEnd front_;
  navigation::RepeatPipeline repeat_;
};

class PipelineFactory final : public PassFactory {
 public:
  PipelineFactory(const camera::StereoRig& rig, const geometry::Transform& T_v_c,
                  const Config& config, navigation::Executor preload)
      : rig_(rig), T_v_c_(T_v_c), config_(config), preload_(std::move(preload)) {}

  std::unique_ptr<Pass> makeTeach(const TeachRequest& request,
                                  const std::filesystem::path& store) override {
    map::MapMetadata metadata;
    metadata.rig = rig_;
    metadata.T_v_c = T_v_c_;
    metadata.feature_type = config_.front_end.extractor.feature_type;
    metadata.source = request.source;
    return std::make_unique<TeachPass>(store, metadata, config_, request.replace);
  }
  std::unique_ptr<Pass> makeRepeat(const RepeatRequest& request,
                                   const std::filesystem::path& store) override {
    return std::make_unique<RepeatPass>(store, rig_, request, config_, preload_);
  }

 private:
  camera::StereoRig rig_;
  geometry::Transform T_v_c_;
  Config config_;
  navigation::Executor preload_;
};

}  // namespace

std::unique_ptr<PassFactory> makePipelineFactory(const camera::StereoRig& rig,
                                                 const geometry::Transform& T_v_c,
                                                 const Config& config,
                                                 navigation::Executor preload) {
  return std::make_unique<PipelineFactory>(rig, T_v_c, config, std::move(preload));
}

}  // namespace vtr::runtime
