#pragma once
// The runtime's types as vtr_msgs messages (ros/msg): the snapshot as Status, a pass
// outcome or a refusal as PassResult, the route catalogue as RouteInfo. Pure conversions.
#include <vtr_msgs/PassResult.h>
#include <vtr_msgs/RouteInfo.h>
#include <vtr_msgs/Status.h>

#include "vtr/map/route_catalog.hpp"
#include "vtr/runtime/command.hpp"
#include "vtr/runtime/snapshot.hpp"

namespace vtr::ros_edge {

vtr_msgs::Status statusOf(const runtime::Snapshot& snapshot, const std::string& vehicle_frame);
vtr_msgs::PassResult resultOf(const runtime::PassOutcome& outcome);
/// A command that was refused: outcome "refused", the refusal's code and reason.
vtr_msgs::PassResult refusedResult(const runtime::CommandResult& refused, std::string kind,
                                   std::string route);
vtr_msgs::RouteInfo routeOf(const map::RouteInfo& info);

}  // namespace vtr::ros_edge
