// The teach and repeat passes of pass.hpp on the navigation pipelines.
#include <chrono>

#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/runtime/pass.hpp"

namespace vtr::runtime {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

class TeachPass final : public Pass {
 public:
  TeachPass(const std::filesystem::path& store, map::MapMetadata metadata, const Config& config,
            bool replace)
      : front_(metadata.rig, config.front_end), teach_(store, metadata, config.teach, replace) {}

  PassFrame process(const StereoInput& input, double) override {
    const navigation::TrackedFrame tracked =
        front_.process(input.pair.left, input.pair.right, input.pair.stamp);
    PassFrame out;
    out.times.extract_ms = tracked.extract_ms;
    out.times.odometry_ms = tracked.odometry_ms;
    const auto start = Clock::now();
    if (!hold_) teach_.process(tracked);
    out.times.teach_ms = msSince(start);
    out.times.pipeline_ms = out.times.extract_ms + out.times.odometry_ms + out.times.teach_ms;
    TeachState state;
    state.submaps_written = teach_.submapsWritten();
    state.length_m = teach_.lengthM();
    state.tracked = tracked.estimate.status != odometry::TrackingStatus::kPredicted;
    state.vo_inliers = tracked.estimate.inliers;
    out.teach = state;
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
  navigation::TeachPipeline teach_;
  bool hold_ = false;
};

RepeatState repeatState(const navigation::RepeatFrame& f, const navigation::RepeatPipeline& p,
                        bool reverse) {
  RepeatState s;
  s.submap = f.submap.value;
  s.route_index = f.route_index;
  s.route_submaps = p.route().size();
  s.reverse = reverse;
  s.starting = f.starting;
  s.T_m_v = f.T_m_v;
  s.pose_p = f.pose_p;
  s.lateral_error = f.lateral_error;
  s.heading_error = f.heading_error;
  s.localized = f.localized;
  s.candidates = f.candidates;
  s.matches = f.matches;
  s.inliers = f.inliers;
  s.experience_inliers = f.experience_inliers;
  s.experiences_selected = f.experiences_selected;
  s.carried = f.carried;
  s.experiences_stored = p.experienceReport().stored;
  s.quality = f.quality;
  s.localization_reason = f.localization_reason;
  s.unlocalized_distance = f.unlocalized_distance;
  s.route_distance = f.route_distance;
  s.route_to_go = f.route_to_go;
  s.handoff = f.handoff;
  s.handoff_waited = f.handoff_waited;
  s.handoffs = p.handoffs();
  s.route_state = f.state;
  if (const auto submap = p.currentSubmap(); submap && !submap->reference.empty())
    s.submap_origin_stamp = submap->reference.front().timestamp;
  return s;
}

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
             const RepeatRequest& request, const Config& config)
      : front_(rig, config.front_end),
        reverse_(request.reverse),
        repeat_(navigation::openRepeatStore(store, recording(request, config),
                                            {config.repeat.experiences.max_per_submap}),
                rig, request.reverse ? control::Direction::kReverse : control::Direction::kForward,
                withRecording(config.repeat, recording(request, config)), request.start) {
    repeat_.describePass(request.label, request.changes);
  }

  PassFrame process(const StereoInput& input, double dt) override {
    const navigation::TrackedFrame tracked =
        front_.process(input.pair.left, input.pair.right, input.pair.stamp);
    const navigation::RepeatFrame f = repeat_.process(tracked, dt);
    PassFrame out;
    out.sends_command = true;
    out.command = f.command;
    out.times.extract_ms = f.times.extract_ms;
    out.times.odometry_ms = f.times.odometry_ms;
    out.times.localize_ms = f.times.localize_ms;
    out.times.control_ms = f.times.control_ms;
    out.times.pipeline_ms = f.times.total_ms;
    out.repeat = repeatState(f, repeat_, reverse_);
    out.features = f.features;
    if (f.state == navigation::RouteState::kComplete) out.end = PassFrame::End::kComplete;
    if (f.state == navigation::RouteState::kStopped) {
      out.end = PassFrame::End::kStopped;
      out.stop_reason = std::string(navigation::toString(f.stop_reason)) + ": " + f.message;
    }
    return out;
  }
  void setHold(bool hold) override { repeat_.setHold(hold); }
  void stop(const std::string& why) override { repeat_.stop(why); }
  std::string finish(std::optional<navigation::TeachSummary>&) override { return {}; }
  std::string abandon(bool) override { return {}; }

 private:
  navigation::FrontEnd front_;
  bool reverse_;
  navigation::RepeatPipeline repeat_;
};

class PipelineFactory final : public PassFactory {
 public:
  PipelineFactory(const camera::StereoRig& rig, const geometry::Transform& T_v_c,
                  const Config& config)
      : rig_(rig), T_v_c_(T_v_c), config_(config) {}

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
    return std::make_unique<RepeatPass>(store, rig_, request, config_);
  }

 private:
  camera::StereoRig rig_;
  geometry::Transform T_v_c_;
  Config config_;
};

}  // namespace

std::unique_ptr<PassFactory> makePipelineFactory(const camera::StereoRig& rig,
                                                 const geometry::Transform& T_v_c,
                                                 const Config& config) {
  return std::make_unique<PipelineFactory>(rig, T_v_c, config);
}

}  // namespace vtr::runtime
