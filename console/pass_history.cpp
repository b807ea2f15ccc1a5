#include "console/pass_history.hpp"

#include <cmath>
#include <cstdio>
#include <future>
#include <numbers>

#include "vtr/geometry/rotations.hpp"
#include "vtr/observers/truth_track.hpp"
#include "vtr/report/repeat_report.hpp"
#include "vtr/runtime/route_name.hpp"

namespace vtr::console {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr std::size_t kMaxPoints = 50000;  ///< a pass's track beyond this keeps every other point

std::filesystem::path teachTrackFile(const std::filesystem::path& maps, const std::string& route) {
  return maps / (route + ".teach_gt.tum");
}

geometry::Pose2D topDown(const geometry::Transform& T) {
  const geometry::Vec3 x = T.rotation().col(0);
  return {T.translation().x(), T.translation().y(), std::atan2(x.y(), x.x())};
}

void thin(std::vector<TrackPoint>& points) {
  if (points.size() < kMaxPoints) return;
  std::vector<TrackPoint> kept;
  for (std::size_t i = 0; i < points.size(); i += 2) kept.push_back(points[i]);
  points.swap(kept);
}

}  // namespace

/// What one pass needs frame by frame (processing thread only, then the worker's).
struct PassHistory::Current {
  std::uint64_t id = 0;
  bool teach = false;
  std::string route;
  std::vector<io::StampedPose> truth;   ///< true vehicle poses of the pass
  std::vector<io::StampedPose> taught;  ///< repeat: the route's true taught track
  std::unique_ptr<eval::GroundTrack> track;
  std::unique_ptr<observers::TruthProjector> projector;
  std::unique_ptr<observers::RepeatMetricsObserver> metrics;
  std::int64_t store_pass = 0;
  bool reverse = false;
};

PassHistory::PassHistory(std::filesystem::path maps, std::vector<io::StampedPose> world_track)
    : world_track_(std::move(world_track)), shared_(std::make_shared<Shared>()) {
  shared_->maps = std::move(maps);
}

PassHistory::~PassHistory() {
  // The report of a pass that has just ended is still written (at most 10 s), then the worker
  // stops.
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> written = done->get_future();
  reports_.post([done] { done->set_value(); });
  written.wait_for(std::chrono::seconds(10));
  reports_.stop(std::chrono::seconds(1));
}

void PassHistory::begin(const runtime::Snapshot& s) {
  auto c = std::make_shared<Current>();
  c->id = s.pass.value;
  const runtime::Mode kind = s.mode == runtime::Mode::kPaused ? s.paused_from : s.mode;
  c->teach = kind == runtime::Mode::kTeaching;
  c->route = s.route;
  if (!c->teach) {
    const std::filesystem::path own = teachTrackFile(shared_->maps, s.route);
    try {
      c->taught = std::filesystem::exists(own) ? io::readTrajectory(own, io::TrajectoryFormat::kTum)
                                               : world_track_;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vtr console: %s (true errors against the world's route)\n", e.what());
      c->taught = world_track_;
    }
    if (c->taught.size() >= 2) {
      c->track = std::make_unique<eval::GroundTrack>(observers::groundTrack(c->taught));
      c->projector = std::make_unique<observers::TruthProjector>(*c->track);
      c->metrics = std::make_unique<observers::RepeatMetricsObserver>(
          "pass " + std::to_string(c->id), c->taught);
    }
  }
  current_ = c;
  PassRecord r;
  r.id = c->id;
  r.route = s.route;
  r.kind = c->teach ? "teach" : "repeat";
  r.reverse = s.repeat && s.repeat->reverse;
  const std::lock_guard lock(shared_->mutex);
  shared_->passes.push_back(std::move(r));
}

void PassHistory::onSnapshot(const runtime::SnapshotPtr& s) {
  if (s->pass.value != 0 && (!current_ || current_->id != s->pass.value)) begin(*s);
  if (!current_ || !s->frame || (!s->teach && !s->repeat)) return;
  Current& c = *current_;
  if (c.metrics) c.metrics->onSnapshot(s);
  if (s->truth) c.truth.push_back({s->stamp, s->truth->T_w_v});
  TrackPoint p;
  p.ms = s->times.pipeline_ms;
  if (s->teach) {
    p.distance = s->teach->length_m;
    p.submap = -1;
    p.pose = topDown(s->teach->T_v0_v);
    p.inliers = s->teach->vo_inliers;
    p.localized = s->teach->tracked;
  } else {
    const navigation::RepeatFrame& r = *s->repeat;
    p.distance = r.route_distance;
    p.submap = r.submap.value;
    p.pose = r.pose_p;
    p.lateral = r.lateral_error;
    p.heading_deg = r.heading_error * kDeg;
    p.inliers = r.inliers;
    p.localized = r.localized;
    p.handoff = r.handoff;
    p.starting = r.starting;
    c.store_pass = r.store_pass;
    c.reverse = r.reverse;
    if (c.projector && s->truth)
      p.true_lateral = c.projector->project(s->truth->T_w_v).projection.lateral;
  }
  const std::lock_guard lock(shared_->mutex);
  std::vector<PassRecord>& passes = shared_->passes;
  if (passes.empty() || passes.back().id != c.id) return;
  passes.back().reverse = c.reverse;
  passes.back().points.push_back(p);
  thin(passes.back().points);
}

void PassHistory::onOutcome(const runtime::PassOutcome& outcome) {
  std::shared_ptr<Current> current;
  if (current_ && current_->id == outcome.pass.value) current.swap(current_);
  PassRecord record;
  {
    const std::lock_guard lock(shared_->mutex);
    for (PassRecord& r : shared_->passes)
      if (r.id == outcome.pass.value) {
        r.outcome = outcome;
        record.id = r.id;
        record.route = r.route;
        record.kind = r.kind;
        record.outcome = outcome;
      }
  }
  if (!current || record.id == 0) return;
  reports_.post([shared = shared_, record, current] { writeReports(shared, record, current); });
}

void PassHistory::writeReports(const std::shared_ptr<Shared>& shared, PassRecord record,
                               const std::shared_ptr<Current>& c) {
  const std::filesystem::path& maps = shared->maps;
  try {
    const bool saved = record.outcome->outcome == runtime::OutcomeKind::kCompleted;
    if (c->teach && saved && c->truth.size() >= 2)
      io::writeTrajectory(teachTrackFile(maps, c->route), c->truth, io::TrajectoryFormat::kTum);
    const std::int64_t store_pass = c->teach ? 1 : c->store_pass;
    const std::string folder = store_pass > 0 ? "pass-" + std::to_string(store_pass)
                                              : "session-pass-" + std::to_string(record.id);
    if (runtime::routeNameError(record.route)) return;
    const std::filesystem::path dir = maps / "reports" / record.route / folder;
    report::RepeatReport r;
    r.title = "vtr console: " + record.kind + " of route " + record.route + " (" +
              std::string(runtime::toString(record.outcome->outcome)) + ")";
    r.notes = record.outcome->reason + "\n";
    if (c->teach) {
      if (c->truth.size() < 2) return;
      r.teach = observers::passTrack("teach", c->truth);
    } else {
      if (!c->metrics) return;
      observers::RepeatResult result = c->metrics->result();
      r.teach = observers::passTrack("teach", c->taught);
      r.repeats.push_back(result.track);
      r.summaries.push_back(result.summary);
    }
    report::writeRepeatReport(dir, r);
    const std::string url = "/reports/" + record.route + "/" + folder + "/index.html";
    const std::lock_guard lock(shared->mutex);
    for (PassRecord& p : shared->passes)
      if (p.id == record.id) p.report = url;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtr console: the report of pass %llu was not written: %s\n",
                 static_cast<unsigned long long>(record.id), e.what());
  }
}

std::vector<PassRecord> PassHistory::passes() const {
  const std::lock_guard lock(shared_->mutex);
  std::vector<PassRecord> out;
  for (const PassRecord& r : shared_->passes) {
    PassRecord copy = r;
    copy.points.clear();
    out.push_back(std::move(copy));
  }
  return out;
}

std::optional<PassRecord> PassHistory::pass(std::uint64_t id, std::size_t from) const {
  const std::lock_guard lock(shared_->mutex);
  for (const PassRecord& r : shared_->passes) {
    if (r.id != id) continue;
    PassRecord copy = r;
    copy.points.assign(
        r.points.begin() + static_cast<std::ptrdiff_t>(std::min(from, r.points.size())),
        r.points.end());
    return copy;
  }
  return std::nullopt;
}

std::optional<TrackPoint> PassHistory::latest() const {
  const std::lock_guard lock(shared_->mutex);
  const std::vector<PassRecord>& passes = shared_->passes;
  if (passes.empty() || passes.back().outcome || passes.back().points.empty()) return std::nullopt;
  return passes.back().points.back();
}

}  // namespace vtr::console
