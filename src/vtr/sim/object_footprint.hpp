#pragma once
// Where objects stand on the ground plane (x, y) and how far things are from them: a box's
// footprint is its rotated rectangle, a rock's a disc of 1.2 radii (its mesh's reach). Used
// by the route's clearance check (route_clearance.hpp) and the rover's contacts with objects
// (rover_contact.hpp).
#include <optional>

#include "vtr/sim/world.hpp"

namespace vtr::sim {

/// Where along a segment (t in [0, 1]) it comes closest to a footprint, and how close.
struct SegmentApproach {
  double t = 0.0;
  double distance = 0.0;  ///< 0 when the segment enters the footprint (t: where it does)
};

SegmentApproach pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b);
SegmentApproach segmentToBox(const Object& box, Vec2 a, Vec2 b);
SegmentApproach segmentToDisc(const Vec2& centre, double radius, const Vec2& a, const Vec2& b);
/// Segment a-b to the object's footprint.
SegmentApproach segmentToObject(const Object& o, const Vec2& a, const Vec2& b);

/// Radius of a disc around the object's centre that holds its footprint.
double footprintRadius(const Object& o);

/// Absolute heights of the object's bottom and top.
struct HeightRange {
  double bottom = 0.0, top = 0.0;
};
HeightRange objectHeightRange(const World& world, const Object& o);

/// A rectangle on the ground: the rover's body.
struct Footprint {
  Vec2 centre = Vec2::Zero();
  double yaw = 0.0;
  Vec2 half = Vec2(0.5, 0.4);  ///< half length (along yaw), half width
};

/// Distance between the rectangle and the object's footprint (0 when they overlap).
double footprintDistance(const Footprint& f, const Object& o);

}  // namespace vtr::sim
