#pragma once
// The map side of the node's outputs, on a thread of its own (a kLatest observer: it reads
// the map store, which must not delay a frame):
//   path        nav_msgs/Path, the taught path of the current submap in its frame m
//               (the submap frame of ros_outputs.hpp), sent when the submap changes
//   routes      vtr_msgs/RouteList, latched: the route catalogue, sent at start and after
//               every pass
#include <ros/ros.h>

#include <filesystem>
#include <memory>
#include <mutex>

#include "vtr/map/map_store.hpp"
#include "vtr/runtime/observer.hpp"

namespace vtr::ros_edge {

class PathPublisher final : public runtime::Observer {
 public:
  PathPublisher(ros::NodeHandle& nh, std::filesystem::path maps, std::string submap_frame);
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  void onOutcome(const runtime::PassOutcome& outcome) override;
  runtime::ObserverDelivery delivery() const override { return runtime::ObserverDelivery::kLatest; }
  /// Publishes the route list now.
  void publishRoutes();

 private:
  void publishPath(const std::string& route, map::SubmapId submap, double stamp);

  std::filesystem::path maps_;
  std::string submap_frame_;
  ros::Publisher path_, routes_;
  std::mutex mutex_;
  std::string route_;
  std::optional<map::MapStore> store_;
  std::int64_t submap_ = -1;
};

}  // namespace vtr::ros_edge
