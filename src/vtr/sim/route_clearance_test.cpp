// A route through or too close to an object is refused on loading, naming the object and the
// distance along the route; generated worlds never have one.
#include "vtr/sim/route_clearance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "vtr/sim/route_generator.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::sim {
namespace {

namespace fs = std::filesystem;

/// A world file in its own temporary folder, removed with it.
class TempWorld {
 public:
  TempWorld(const std::string& name, const std::string& text) {
    std::string pattern = (fs::temp_directory_path() / "vtr_clearance.XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
    path_ = (dir_ / (name + ".yaml")).string();
    std::ofstream(path_) << text;
  }
  ~TempWorld() { fs::remove_all(dir_); }
  const std::string& path() const { return path_; }

 private:
  fs::path dir_;
  std::string path_;
};

std::string loadError(const std::string& path) {
  try {
    loadWorld(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const std::string kStraight = "route: {waypoints: [[0, 0], [20, 0]]}\n";
const std::string kNeeds =
    "; the rover needs 0.65 m clear of every object (half-width 0.35 m + margin 0.30 m)";

TEST(RouteClearance, ABoxCentred40CmFromTheRouteIsRefusedNamingItAndWhere) {
  const TempWorld world("box_on_route",
                        "vtr_world: 1\n" + kStraight +
                            "objects:\n"
                            "  - {type: rock, centre: [4, 3], radius: 0.5}\n"
                            "  - {type: box, centre: [10, 0.4], size: [1, 1, 1]}\n");
  EXPECT_NO_THROW(loadWorldFile(world.path()));  // it reads; loading it as a world refuses it
  EXPECT_EQ(loadError(world.path()), world.path() +
                                         ": route: passes through objects[1] (box at [10, 0.4]) "
                                         "at 9.5 m along the route" +
                                         kNeeds);
}

TEST(RouteClearance, TooCloseIsRefusedWithTheDistanceAndFarEnoughLoads) {
  // A rock's mesh reaches 1.2 radii: 0.3 m here, so its edge is 0.60 m from the route.
  const TempWorld near(
      "rock_near",
      "vtr_world: 1\n" + kStraight + "objects: [{type: rock, centre: [10, -0.9], radius: 0.25}]\n");
  EXPECT_EQ(loadError(near.path()), near.path() +
                                        ": route: passes 0.60 m from objects[0] (rock at [10, "
                                        "-0.9]) at 10.0 m along the route" +
                                        kNeeds);
  const TempWorld far("rock_far",
                      "vtr_world: 1\n" + kStraight +
                          "objects: [{type: rock, centre: [10, -0.96], radius: 0.25}]\n");
  EXPECT_EQ(loadError(far.path()), "");
  const World w(loadWorldFile(far.path()));
  EXPECT_TRUE(routeObstructions(w).empty());
  RouteClearanceConfig wider;
  wider.margin = 0.4;
  const std::vector<RouteObstruction> found = routeObstructions(w, wider);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].object, "objects[0] (rock at [10, -0.96])");
  EXPECT_EQ(found[0].index, std::optional<std::size_t>(0));
  EXPECT_NEAR(found[0].approach.s, 10.0, 1e-6);
  EXPECT_NEAR(found[0].approach.distance, 0.66, 1e-6);
}

TEST(RouteClearance, RotatedBoxesAreMeasuredOnTheirFootprint) {
  // A 2 x 0.2 m box turned 90 deg: its long side across the route, 0.1 m deep along it.
  WorldSpec spec;
  spec.source = "code";
  spec.route_waypoints = {{0, 0}, {20, 0}};
  Object wall;
  wall.centre = Vec2(10, 1.7);
  wall.size = geometry::Vec3(2.0, 0.2, 1.0);
  wall.yaw = M_PI / 2;  // spans y 0.7 to 2.7
  spec.objects.push_back(wall);
  std::vector<RouteObstruction> found = routeObstructions(World(spec));
  EXPECT_TRUE(found.empty());
  spec.objects[0].centre.y() = 1.6;  // now 0.6 m from the route
  found = routeObstructions(World(spec));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].approach.distance, 0.6, 1e-9);
}

TEST(RouteClearance, RoofsAndLintelsArePassedUnderAndWallsWithoutADoorAreNot) {
  const std::string zone =
      "zones:\n"
      "  - {name: shed, indoor: true, min: [5, -3], max: [15, 3], roof: 3.0,\n"
      "     doors: [{side: x_min, at: 0, width: 2.0, height: 2.5}%s]}\n";
  const std::string both = ", {side: x_max, at: 0, width: 2.0, height: 2.5}";
  char text[512];
  std::snprintf(text, sizeof text, zone.c_str(), both.c_str());
  const TempWorld through(
      "through_doors",
      "vtr_world: 1\n" + kStraight + text +
          "objects: [{type: box, centre: [17, 0], size: [1, 4, 1], base_z: 2.0}]\n");
  EXPECT_EQ(loadError(through.path()), "");
  std::snprintf(text, sizeof text, zone.c_str(), "");
  const TempWorld blocked("no_far_door", "vtr_world: 1\n" + kStraight + text);
  EXPECT_EQ(loadError(blocked.path()),
            blocked.path() +
                ": route: passes through zone 'shed' wall (box at [15, 0]) at 14.9 m along the "
                "route" +
                kNeeds);
}

TEST(RouteClearance, EveryShippedWorldLoadsWithRoomForTheRover) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(VTR_SOURCE_DIR "/config/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_EQ(loadError(entry.path().string()), "");
    ++count;
  }
  EXPECT_GE(count, 6);
}

// 200 seeds at each of several lengths: no object of a generated world is in the rover's way,
// and none comes within 0.5 m more (room for the "objects" appearance change's moves).
TEST(RouteClearance, GeneratedWorldsNeverPutAnObjectInTheWay) {
  RouteClearanceConfig roomy;
  roomy.margin += 0.5;
  int worlds = 0, objects = 0;
  for (double length : {60.0, 150.0, 400.0}) {
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
      const World world(generateWorld({.length = length, .seed = seed}));
      const std::vector<RouteObstruction> found = routeObstructions(world, roomy);
      EXPECT_TRUE(found.empty()) << "generated:" << length << ":" << seed << ": "
                                 << found.front().object << " at "
                                 << found.front().approach.distance << " m";
      ++worlds;
      objects += static_cast<int>(world.spec().objects.size());
    }
  }
  EXPECT_EQ(worlds, 600);
  EXPECT_GT(objects, 600 * 10);  // the check found objects to look at
  EXPECT_EQ(loadError("generated:2000:7"), "");
}

}  // namespace
}  // namespace vtr::sim
