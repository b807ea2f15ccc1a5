#pragma once
// A route drawn from above for the console's map: every submap's reference path in one route
// frame r (the projection frame p of the route's first submap), chained through the stored
// edges the way the repeat hands over, T_r_pk = T_p0_m0 T_m0_mk T_mk_pk. There is no global
// map behind it: the frame is for drawing only, and it drifts like the teach's VO did.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "vtr/geometry/pose2d.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::console {

struct SubmapLayout {
  std::int64_t id = 0;
  std::size_t index = 0;               ///< in the route (teach order)
  geometry::Transform T_r_p;           ///< the submap's projection frame in r
  std::vector<geometry::Pose2D> path;  ///< its reference poses in r (x, y, heading)
};

struct RouteLayout {
  std::vector<SubmapLayout> submaps;
  /// Position of index by submap id.
  std::map<std::int64_t, std::size_t> by_id;
  /// A 2D pose in submap `id`'s projection frame p, in r (nothing for an unknown id).
  std::optional<geometry::Pose2D> inRoute(std::int64_t id, const geometry::Pose2D& pose_p) const;
};

/// Reads the store of `file` (every submap, once). Throws what MapStore throws, or
/// std::runtime_error for a broken chain.
RouteLayout layoutOf(const std::filesystem::path& file);

/// Layouts by file, read again only when the file changed (size or time).
class LayoutCache {
 public:
  std::shared_ptr<const RouteLayout> get(const std::filesystem::path& file);

 private:
  struct Entry {
    std::filesystem::file_time_type time;
    std::uintmax_t size = 0;
    std::shared_ptr<const RouteLayout> layout;
  };
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace vtr::console
