#pragma once
// A simulated world: terrain, zones (indoor halls and corridors, outdoor
// areas), static and movable objects, gravel regions, lighting and the route.
// A WorldSpec is plain data (loaded from YAML by world_file.hpp or made by
// route_generator.hpp); World adds the evaluated terrain and smoothed route.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/sim/renderer.hpp"
#include "vtr/sim/route.hpp"
#include "vtr/sim/terrain.hpp"

namespace vtr::sim {

struct Door {
  enum class Side { kXMin, kXMax, kYMin, kYMax };
  Side side = Side::kXMax;
  double at = 0.0;  ///< coordinate of the door centre along its wall
  double width = 2.0;
  double height = 2.5;
};

/// An axis-aligned zone. Indoor zones are lit by lamps and get a roof at
/// `roof_height` (absolute z) and, when `walls`, four walls with doors.
struct Zone {
  std::string name;
  bool indoor = false;
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  double roof_height = 4.0;
  double floor_height = -1.0;  ///< walls start here (below the ground is fine)
  bool walls = true;
  std::vector<Door> doors;
  bool contains(double x, double y) const {
    return x >= min.x() && x <= max.x() && y >= min.y() && y <= max.y();
  }
};

struct Object {
  enum class Kind { kBox, kRock };
  Kind kind = Kind::kBox;
  Vec2 centre = Vec2::Zero();
  double yaw = 0.0;
  geometry::Vec3 size{1.0, 1.0, 1.0};  ///< box extents; rocks use size.x() as radius
  double base_z = 0.0;                 ///< bottom height when not `on_ground`
  bool on_ground = true;               ///< bottom at the terrain height at the centre
  Surface surface;
  bool movable = false;  ///< moved by the "objects" appearance change
};

struct WorldSpec {
  std::string name = "unnamed";
  std::string source = "<built in>";  ///< file it came from, for messages
  std::uint64_t seed = 1;
  TerrainConfig terrain;
  std::vector<Zone> zones;
  std::vector<Object> objects;
  std::vector<MaterialRegion> gravel_regions;  ///< shifted by the "gravel" change
  Lighting lighting;
  std::vector<Vec2> route_waypoints;
};

class World {
 public:
  /// Throws std::invalid_argument naming spec.source when the route is unusable.
  explicit World(WorldSpec spec);

  const WorldSpec& spec() const { return spec_; }
  const Terrain& terrain() const { return *terrain_; }
  const Route& route() const { return route_; }
  /// Ground height (the terrain; objects are not drivable).
  double groundHeight(double x, double y) const { return terrain_->height(x, y); }
  bool indoor(double x, double y) const;
  /// Every object including the walls and roofs generated for zones.
  const std::vector<Object>& allObjects() const { return objects_; }

 private:
  WorldSpec spec_;
  std::unique_ptr<Terrain> terrain_;
  Route route_;
  std::vector<Object> objects_;
};

/// Boxes for a zone's walls (split around doors) and roof.
std::vector<Object> zoneStructure(const Zone& zone);

}  // namespace vtr::sim
