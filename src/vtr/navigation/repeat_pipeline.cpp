#include "vtr/navigation/repeat_pipeline.hpp"

#include <chrono>
#include <map>
#include <set>

#include "vtr/map/projection_frame.hpp"
#include "vtr/navigation/submap_localizer_adapter.hpp"

namespace vtr::navigation {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

map::MapStore openStore(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw RepeatRefused("map " + file.string() + " does not exist");
  try {
    return map::MapStore::open(file);
  } catch (const std::exception& e) {
    throw RepeatRefused(std::string("cannot repeat on map ") + file.string() + ": " + e.what());
  }
}

std::unique_ptr<MapLocalizer> makeLocalizer(const camera::StereoRig& rig,
                                            const RepeatConfig& config) {
  return std::make_unique<SubmapLocalizerAdapter>(rig, config.localization);
}

std::vector<RouteSubmapId> routeIds(const std::vector<map::SubmapId>& chain) {
  std::vector<RouteSubmapId> ids;
  for (map::SubmapId id : chain) ids.push_back(RouteSubmapId{id.value});
  return ids;
}

const std::vector<map::SubmapId>& checked(const std::vector<map::SubmapId>& chain,
                                          const map::MapStore& store,
                                          const camera::StereoRig& rig) {
  const camera::StereoRig& taught = store.metadata().rig;
  if (!camera::sameRig(taught, rig))
    throw RepeatRefused("map " + store.file().string() +
                        " was taught with another camera rig (fx " + std::to_string(taught.fx) +
                        ", baseline " + std::to_string(taught.baseline) + ", " +
                        std::to_string(taught.width) + "x" + std::to_string(taught.height) +
                        ") than the one repeating (fx " + std::to_string(rig.fx) + ", baseline " +
                        std::to_string(rig.baseline) + ", " + std::to_string(rig.width) + "x" +
                        std::to_string(rig.height) + ")");
  return chain;
}

}  // namespace

std::vector<map::SubmapId> routeChain(const map::MapStore& store) {
  const std::vector<map::SubmapInfo> infos = store.listSubmaps();
  if (infos.empty()) throw RepeatRefused("map " + store.file().string() + " holds no submap");
  std::map<map::SubmapId, map::SubmapId> next;
  std::set<map::SubmapId> has_previous;
  for (const map::SubmapEdge& e : store.edges()) {
    if (!next.emplace(e.from, e.to).second || !has_previous.insert(e.to).second)
      throw RepeatRefused("map " + store.file().string() + ": the route branches at submap " +
                          std::to_string(e.from.value));
  }
  std::vector<map::SubmapId> chain;
  for (const map::SubmapInfo& info : infos)
    if (!has_previous.contains(info.id)) chain.push_back(info.id);
  if (chain.size() != 1)
    throw RepeatRefused("map " + store.file().string() + ": the submaps do not form one chain (" +
                        std::to_string(chain.size()) + " starts)");
  for (auto it = next.find(chain.back()); it != next.end() && chain.size() <= infos.size();
       it = next.find(chain.back()))
    chain.push_back(it->second);
  if (chain.size() != infos.size())
    throw RepeatRefused("map " + store.file().string() + ": the edges link " +
                        std::to_string(chain.size()) + " of " + std::to_string(infos.size()) +
                        " submaps");
  return chain;
}

std::optional<geometry::Transform> edgeTransform(const map::Submap& from, const map::Submap& to) {
  for (const map::Submap* s : {&from, &to}) {
    for (const map::SubmapEdge& e : s->edges) {
      if (e.from == to.id && e.to == from.id) return e.T_from_to;            // T_mto_mfrom
      if (e.from == from.id && e.to == to.id) return e.T_from_to.inverse();  // (T_mfrom_mto)^-1
    }
  }
  return std::nullopt;
}

std::vector<control::Pose2D> referencePath2d(const map::Submap& submap) {
  std::vector<control::Pose2D> path;
  for (const map::ReferencePose& r : submap.reference) {
    const map::Pose2 p = map::toPose2(r.T_p_v);
    path.push_back({p.x, p.y, p.theta});
  }
  return path;
}

RepeatPipeline::RepeatPipeline(const std::filesystem::path& store_file,
                               const camera::StereoRig& rig, control::Direction direction,
                               RepeatConfig config, std::unique_ptr<MapLocalizer> localizer)
    : store_(openStore(store_file)),
      rig_(rig),
      direction_(direction),
      config_(std::move(config)),
      localizer_(localizer ? std::move(localizer) : makeLocalizer(rig, config_)),
      chain_(checked(routeChain(store_), store_, rig)),
      route_(routeIds(chain_), direction, config_.route),
      tracker_(config_.tracker),
      T_c_v_(store_.metadata().T_v_c.inverse()) {}

RepeatPipeline::~RepeatPipeline() {
  if (next_.valid()) next_.wait();
}

control::Pose2D RepeatPipeline::poseInP() const {
  const map::Pose2 p = map::projectTo2d(current_->T_m_p, T_m_c_ * T_c_v_);
  return {p.x, p.y, p.theta};
}

void RepeatPipeline::preloadNext() {
  next_id_.reset();
  const auto it = std::find(chain_.begin(), chain_.end(), current_->id);
  const auto index = static_cast<std::size_t>(it - chain_.begin());
  if (direction_ == control::Direction::kForward && index + 1 < chain_.size())
    next_id_ = chain_[index + 1];
  if (direction_ == control::Direction::kReverse && index > 0) next_id_ = chain_[index - 1];
  if (!next_id_) return;
  const map::SubmapId id = *next_id_;
  next_ = std::async(std::launch::async, [this, id] {
    return std::shared_ptr<const map::Submap>(std::make_shared<map::Submap>(store_.loadSubmap(id)));
  });
}

bool RepeatPipeline::tryHandoff(bool& waited) {
  if (!next_.valid()) {
    route_.stop("handoff due but no next submap is loading");
    return false;
  }
  // Loaded on entering the current submap, so normally ready; if not, wait for it here
  // rather than drive on with the old submap or skip the frame.
  waited = next_.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
  std::shared_ptr<const map::Submap> next;
  try {
    next = next_.get();
  } catch (const std::exception& e) {
    route_.stop(std::string("loading the next submap failed: ") + e.what());
    return false;
  }
  const std::optional<geometry::Transform> T_mnew_mold = edgeTransform(*current_, *next);
  if (!T_mnew_mold) {
    route_.stop("no edge between submaps " + std::to_string(current_->id.value) + " and " +
                std::to_string(next->id.value));
    return false;
  }
  T_m_c_ = *T_mnew_mold * T_m_c_;  // T_mnew_c = T_mnew_mold * T_mold_c
  current_ = std::move(next);
  localizer_->setSubmap(current_);
  route_.completeHandoff(RouteSubmapId{current_->id.value}, referencePath2d(*current_));
  tracker_.setPath(route_.currentPath(), direction_, route_.currentPathEnd());
  ++handoffs_;
  preloadNext();
  return true;
}

void RepeatPipeline::startRoute(const vision::StereoFrame& frame, RepeatFrame& record) {
  const map::SubmapId first{route_.firstSubmap().value};
  if (!current_) current_ = std::make_shared<map::Submap>(store_.loadSubmap(first));
  const std::size_t k =
      direction_ == control::Direction::kForward ? 0 : current_->reference.size() - 1;
  const geometry::Transform T_m_c0 = current_->T_m_v(k) * T_c_v_.inverse();
  localizer_->setSubmap(current_);
  const MapLocalization loc = localizer_->localize(frame, T_m_c0, true);
  record.localization_reason = loc.reason;
  if (!loc.localized && ++start_failures_ < config_.start_attempts) {
    record.starting = true;  // try the next frame, standing still
    return;
  }
  if (!loc.localized)
    throw RepeatRefused("start refused: " + std::to_string(config_.start_attempts) +
                        " frames in a row do not localize against submap " +
                        std::to_string(first.value) + " of " + store_.file().string() + " (" +
                        loc.reason + "); is the vehicle at the start of the route?");
  T_m_c_ = loc.T_m_c;
  const control::Pose2D pose = poseInP();
  const control::PathProjection proj =
      control::ReferencePath(referencePath2d(*current_)).project(pose);
  if (proj.distance_to_path > config_.max_start_distance_m)
    throw RepeatRefused("start refused: the vehicle is " + std::to_string(proj.distance_to_path) +
                        " m from the taught path (limit " +
                        std::to_string(config_.max_start_distance_m) + " m)");
  route_.start(RouteSubmapId{first.value}, referencePath2d(*current_));
  tracker_.setPath(route_.currentPath(), direction_, route_.currentPathEnd());
  record.localized = true;
  record.matches = loc.matches;
  record.inliers = loc.inliers;
  record.quality = loc.quality;
  started_ = true;
  preloadNext();
}

void RepeatPipeline::localizeFrame(const vision::StereoFrame& frame,
                                   const odometry::FrameEstimate& estimate, RepeatFrame& record) {
  const geometry::Transform prior = T_m_c_ * estimate.T_prev_c;  // T_m_c = T_m_c_prev * T_prev_c
  const MapLocalization loc = localizer_->localize(frame, prior, !last_localized_);
  T_m_c_ = loc.localized ? loc.T_m_c : prior;  // dead reckoning on VO alone when not localized
  record.localized = loc.localized;
  record.matches = loc.matches;
  record.inliers = loc.inliers;
  record.quality = loc.quality;
  record.localization_reason = loc.reason;
  // Distance the vehicle origin moved: |r| of T_v_prev_v = T_v_c T_prev_c T_c_v.
  record.distance_step = (T_c_v_.inverse() * estimate.T_prev_c * T_c_v_).translation().norm();
}

RepeatFrame RepeatPipeline::processImages(const cv::Mat& left, const cv::Mat& right,
                                          double timestamp, double dt) {
  if (!extractor_) {
    extractor_ = std::make_unique<vision::StereoExtractor>(rig_);
    vo_ = std::make_unique<odometry::VisualOdometry>(rig_);
  }
  RepeatStageTimes times;
  auto start = Clock::now();
  const vision::StereoFrame frame = extractor_->extract(left, right, timestamp);
  times.extract_ms = msSince(start);
  start = Clock::now();
  const odometry::FrameEstimate estimate = vo_->process(frame);
  times.odometry_ms = msSince(start);
  return process(frame, estimate, dt, times);
}

RepeatFrame RepeatPipeline::process(const vision::StereoFrame& frame,
                                    const odometry::FrameEstimate& estimate, double dt,
                                    RepeatStageTimes times) {
  RepeatFrame record;
  record.index = frames_++;
  record.timestamp = frame.timestamp;
  auto clock = Clock::now();
  if (!started_)
    startRoute(frame, record);
  else
    localizeFrame(frame, estimate, record);
  if (record.starting) {
    record.submap = current_->id;
    record.times = times;
    return record;
  }
  last_localized_ = record.localized;
  times.localize_ms = msSince(clock);
  clock = Clock::now();
  RouteStatus status = route_.update({poseInP(), record.localized, record.distance_step});
  if (status.state == RouteState::kHandoffDue) {
    record.handoff = tryHandoff(record.handoff_waited);
    if (record.handoff) status = route_.update({poseInP(), record.localized, 0.0});
    if (record.handoff_waited) ++handoff_waits_;
  }
  const control::TrackerOutput out = tracker_.step(poseInP(), dt > 0 ? dt : 0.1);
  record.command = route_.gate(out.command);
  times.control_ms = msSince(clock);
  times.total_ms = times.extract_ms + times.odometry_ms + times.localize_ms + times.control_ms;
  record.times = times;
  record.submap = current_->id;
  record.T_m_v = T_m_c_ * T_c_v_;
  record.pose_p = poseInP();
  const RouteStatus& s = route_.status();
  record.lateral_error = s.lateral_error;
  record.heading_error = s.heading_error;
  record.state = s.state;
  record.stop_reason = s.stop_reason;
  record.message = s.message;
  return record;
}

}  // namespace vtr::navigation
