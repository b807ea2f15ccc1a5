#include "path_publisher.hpp"

#include <nav_msgs/Path.h>
#include <vtr_msgs/RouteList.h>

#include "messages.hpp"
#include "ros_geometry.hpp"
#include "vtr/map/route_catalog.hpp"

namespace vtr::ros_edge {

PathPublisher::PathPublisher(ros::NodeHandle& nh, std::filesystem::path maps,
                             std::string submap_frame)
    : maps_(std::move(maps)),
      submap_frame_(std::move(submap_frame)),
      path_(nh.advertise<nav_msgs::Path>("path", 2, true)),
      routes_(nh.advertise<vtr_msgs::RouteList>("routes", 1, true)) {}

void PathPublisher::publishRoutes() {
  vtr_msgs::RouteList list;
  list.header.stamp = ros::Time::now();
  for (const map::RouteInfo& info : map::listRoutes(maps_)) list.routes.push_back(routeOf(info));
  routes_.publish(list);
}

void PathPublisher::onOutcome(const runtime::PassOutcome&) { publishRoutes(); }

void PathPublisher::publishPath(const std::string& route, map::SubmapId submap, double stamp) {
  if (route != route_ || !store_) {
    store_.reset();
    route_ = route;
    store_.emplace(map::MapStore::open(maps_ / (route + ".vtrmap")));
  }
  const map::Submap s = store_->loadSubmap(submap);
  nav_msgs::Path path;
  path.header.stamp.fromSec(stamp);
  path.header.frame_id = submap_frame_;
  for (std::size_t k = 0; k < s.reference.size(); ++k) {
    geometry_msgs::PoseStamped p;
    p.header = path.header;
    p.pose = poseMsg(s.T_m_v(k));
    path.poses.push_back(p);
  }
  path_.publish(path);
}

void PathPublisher::onSnapshot(const runtime::SnapshotPtr& snapshot) {
  const auto& r = snapshot->repeat;
  if (!r || r->submap.value == submap_) return;
  std::lock_guard lock(mutex_);
  try {
    publishPath(snapshot->route, r->submap, snapshot->stamp);
    submap_ = r->submap.value;
  } catch (const std::exception& e) {  // the map went away: the path is only for viewers
    ROS_WARN_THROTTLE(10.0, "vtr: no path for submap %lld of %s: %s",
                      static_cast<long long>(r->submap.value), snapshot->route.c_str(), e.what());
    submap_ = r->submap.value;
    store_.reset();
  }
}

}  // namespace vtr::ros_edge
