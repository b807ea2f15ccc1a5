#include "console/route_layout.hpp"

#include <cmath>

#include "vtr/map/map_store.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"

namespace vtr::console {
namespace {

geometry::Pose2D topDown(const geometry::Transform& T) {
  const geometry::Vec3 x = T.rotation().col(0);
  return {T.translation().x(), T.translation().y(), std::atan2(x.y(), x.x())};
}

}  // namespace

std::optional<geometry::Pose2D> RouteLayout::inRoute(std::int64_t id,
                                                     const geometry::Pose2D& pose_p) const {
  const auto found = by_id.find(id);
  if (found == by_id.end()) return std::nullopt;
  const geometry::Transform& T_r_p = submaps[found->second].T_r_p;
  const geometry::Vec3 r = T_r_p * geometry::Vec3(pose_p.x, pose_p.y, 0.0);
  const geometry::Pose2D frame = topDown(T_r_p);
  return geometry::Pose2D{r.x(), r.y(), frame.theta + pose_p.theta};
}

RouteLayout layoutOf(const std::filesystem::path& file) {
  const map::MapStore store = map::MapStore::open(file);
  const std::vector<map::SubmapId> chain = navigation::routeChain(store);
  RouteLayout layout;
  geometry::Transform T_m0_m = geometry::Transform::Identity();
  geometry::Transform T_r_m0 = geometry::Transform::Identity();
  std::optional<map::Submap> previous;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    map::Submap submap = store.loadSubmap(chain[k]);
    if (k == 0) {
      T_r_m0 = submap.T_m_p.inverse();
    } else {
      const auto T_prev_this = navigation::edgeTransform(submap, *previous);  // T_mprev_mk
      if (!T_prev_this)
        throw std::runtime_error("map " + file.string() + ": no edge into submap " +
                                 std::to_string(submap.id.value));
      T_m0_m = T_m0_m * *T_prev_this;
    }
    SubmapLayout s;
    s.id = submap.id.value;
    s.index = k;
    s.T_r_p = T_r_m0 * T_m0_m * submap.T_m_p;
    for (const auto& pose : submap.reference) s.path.push_back(topDown(s.T_r_p * pose.T_p_v));
    layout.by_id[s.id] = layout.submaps.size();
    layout.submaps.push_back(std::move(s));
    submap.landmarks_m.resize(3, 0);  // only the geometry is kept
    submap.descriptors.release();
    previous = std::move(submap);
  }
  return layout;
}

std::shared_ptr<const RouteLayout> LayoutCache::get(const std::filesystem::path& file) {
  std::error_code ec;
  const auto time = std::filesystem::last_write_time(file, ec);
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return nullptr;
  {
    const std::lock_guard lock(mutex_);
    const auto found = entries_.find(file.string());
    if (found != entries_.end() && found->second.time == time && found->second.size == size)
      return found->second.layout;
  }
  auto layout = std::make_shared<const RouteLayout>(layoutOf(file));  // outside the lock
  const std::lock_guard lock(mutex_);
  entries_[file.string()] = {time, size, layout};
  return layout;
}

}  // namespace vtr::console
