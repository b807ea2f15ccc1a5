#include "vtr/observers/truth_track.hpp"

#include <numbers>

#include "vtr/geometry/rotations.hpp"

namespace vtr::observers {

eval::PassTrack passTrack(const std::string& name, const std::vector<io::StampedPose>& gt) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  eval::PassTrack t;
  t.name = name;
  double d = 0.0;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const geometry::Vec3 r = gt[i].T.translation();
    if (i > 0) d += (r - gt[i - 1].T.translation()).norm();
    const geometry::YawPitchRoll ypr = geometry::toYawPitchRoll(gt[i].T.rotation());
    t.x.push_back(r.x());
    t.y.push_back(r.y());
    t.distance.push_back(d);
    t.pitch_deg.push_back(ypr.pitch * kDeg);
    t.roll_deg.push_back(ypr.roll * kDeg);
  }
  return t;
}

eval::GroundTrack groundTrack(const std::vector<io::StampedPose>& gt) {
  std::vector<Eigen::Vector2d> xy;
  for (const io::StampedPose& p : gt) xy.emplace_back(p.T.translation().x(), p.T.translation().y());
  return eval::GroundTrack(std::move(xy));
}

void TruthRecorder::onSnapshot(const runtime::SnapshotPtr& s) {
  if (!s->frame || !s->truth) return;
  const std::lock_guard lock(mutex_);
  track_.push_back({s->stamp, s->truth->T_w_v});
}

std::vector<io::StampedPose> TruthRecorder::track() const {
  const std::lock_guard lock(mutex_);
  return track_;
}

}  // namespace vtr::observers
