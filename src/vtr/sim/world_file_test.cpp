// Every shipped world loads; bad world files fail with the file and the key.
#include "vtr/sim/world_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "vtr/sim/route_generator.hpp"
#include "vtr/sim/top_down_map.hpp"

namespace vtr::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(WorldFile, EveryShippedWorldLoadsAndHasARoute) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(VTR_SOURCE_DIR "/config/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    const World world(loadWorldFile(entry.path().string()));
    EXPECT_GT(world.route().length(), 10.0) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(WorldFile, PaperRouteMatchesTheBrief) {
  const World world(loadWorldFile(VTR_SOURCE_DIR "/config/worlds/paper-route.yaml"));
  EXPECT_GE(world.route().length(), 100.0);
  EXPECT_LE(world.route().length(), 200.0);
  const RoutePoint start = world.route().at(0.0);
  const RoutePoint end = world.route().at(world.route().length());
  EXPECT_TRUE(world.indoor(start.x, start.y));
  EXPECT_TRUE(world.indoor(end.x, end.y));
  EXPECT_GT(start.z, 0.9);  // on the raised platform
  double max_pitch = 0.0, max_roll = 0.0;
  for (const AttitudeSample& a : attitudeAlongRoute(world, RoverConfig{})) {
    max_pitch = std::max(max_pitch, std::abs(a.pitch));
    max_roll = std::max(max_roll, std::abs(a.roll));
  }
  EXPECT_GE(max_pitch, 25.0 * kDeg);
  EXPECT_GE(max_roll, 25.0 * kDeg);
  EXPECT_LE(std::max(max_pitch, max_roll), 30.0 * kDeg);
}

TEST(WorldFile, ShadowsAreOnUnlessTheLightingSaysOtherwise) {
  EXPECT_TRUE(loadWorld("paper-route").lighting.shadows);
  const std::string off =
      writeTemp("vtr_world_noshadows.yaml",
                "vtr_world: 1\nlighting: {sun_elevation_deg: 30, shadows: false}\n"
                "route: {waypoints: [[0,0],[5,0]]}\n");
  const WorldSpec spec = loadWorldFile(off);
  EXPECT_FALSE(spec.lighting.shadows);
  EXPECT_NEAR(spec.lighting.sun_direction_w.z(), 0.5, 1e-12);
}

TEST(WorldFile, BadFilesNameTheFileAndTheKey) {
  const std::string missing_route = writeTemp("vtr_world_bad1.yaml", "vtr_world: 1\nname: x\n");
  try {
    loadWorldFile(missing_route);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(missing_route), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("route.waypoints"), std::string::npos);
  }
  const std::string bad_material = writeTemp(
      "vtr_world_bad2.yaml",
      "vtr_world: 1\nterrain: {default_material: lava}\nroute: {waypoints: [[0,0],[5,0]]}\n");
  EXPECT_THROW(loadWorldFile(bad_material), std::invalid_argument);
  const std::string bad_flag =
      writeTemp("vtr_world_bad3.yaml",
                "vtr_world: 1\nlighting: {shadows: maybe}\nroute: {waypoints: [[0,0],[5,0]]}\n");
  try {
    loadWorldFile(bad_flag);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shadows: expected true or false"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadWorldFile("/nonexistent/world.yaml"), std::invalid_argument);
  EXPECT_THROW(loadWorld("no-such-world"), std::invalid_argument);
  EXPECT_THROW(loadWorld("generated:abc"), std::invalid_argument);
}

/// The message of loading a world file with `text`, or "" when it loads.
std::string loadError(const std::string& name, const std::string& text) {
  try {
    loadWorldFile(writeTemp(name, text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WorldFile, RefusesARouteLongerThanTheLimit) {
  const std::string error =
      loadError("vtr_world_far.yaml", "vtr_world: 1\nroute: {waypoints: [[0,0],[1e7,0]]}\n");
  EXPECT_NE(error.find("vtr_world_far.yaml: route.waypoints: the route is 10000 km long; the "
                       "limit is 1000 km"),
            std::string::npos)
      << error;
  // A WorldSpec made in code is held to the same limit.
  WorldSpec spec;
  spec.route_waypoints = {{0, 0}, {2e6, 0}};
  EXPECT_THROW(World{spec}, std::invalid_argument);
  EXPECT_THROW(loadWorld("generated:2000000"), std::invalid_argument);
}

TEST(WorldFile, RefusesNonFiniteAndOutOfRangeNumbers) {
  const std::string route = "route: {waypoints: [[0,0],[5,0]]}\n";
  std::string error = loadError("vtr_world_nan1.yaml", "vtr_world: 1\n" + route +
                                                           "terrain: {hills: [{centre: [3, 0], "
                                                           "height: .nan}]}\n");
  EXPECT_NE(error.find("terrain.hills[0].height: must be a finite number, got .nan"),
            std::string::npos)
      << error;
  error = loadError("vtr_world_nan2.yaml", "vtr_world: 1\nroute: {waypoints: [[0,0],[.nan,0]]}\n");
  EXPECT_NE(error.find("route.waypoints[1][0]: must be a finite number"), std::string::npos)
      << error;
  error = loadError("vtr_world_inf.yaml", "vtr_world: 1\n" + route +
                                              "objects: [{type: box, centre: [1, 1], size: [1, "
                                              "-2, 1]}]\n");
  EXPECT_NE(error.find("objects[0].size[1]: must be in [0, 10000], got -2"), std::string::npos)
      << error;
  error = loadError("vtr_world_sigma.yaml",
                    "vtr_world: 1\n" + route + "terrain: {hills: [{centre: [3, 0], sigma: 0}]}\n");
  EXPECT_NE(error.find("terrain.hills[0].sigma: must be > 0, got 0"), std::string::npos) << error;
  error = loadError("vtr_world_sun.yaml",
                    "vtr_world: 1\n" + route + "lighting: {sun_elevation_deg: 120}\n");
  EXPECT_NE(error.find("lighting.sun_elevation_deg: must be in [-90, 90], got 120"),
            std::string::npos)
      << error;
}

// Found by fuzz/world_file.cpp: a file holding a YAML scalar escaped as YAML::BadSubscript.
TEST(WorldFile, RefusesAFileThatIsNotAMap) {
  for (const char* text : {"vtr_world\n", "- vtr_world: 1\n", "", "42"}) {
    const std::string error = loadError("vtr_world_not_a_map.yaml", text);
    EXPECT_NE(
        error.find("vtr_world_not_a_map.yaml: vtr_world: missing (is this a vtr world file?)"),
        std::string::npos)
        << text << ": " << error;
  }
}

TEST(WorldFile, RefusesAMisspeltKeyNamingTheKnownOnes) {
  std::string error =
      loadError("vtr_world_typo1.yaml",
                "vtr_world: 1\nroute: {waypoints: [[0,0],[5,0]]}\nterrain: {hils: []}\n");
  EXPECT_NE(error.find("vtr_world_typo1.yaml: terrain.hils: unknown key (known here: "
                       "base_height, roughness,"),
            std::string::npos)
      << error;
  error = loadError("vtr_world_typo2.yaml",
                    "vtr_world: 1\nroute: {waypoints: [[0,0],[5,0]]}\nlightning: {sun: 1}\n");
  EXPECT_NE(error.find("lightning: unknown key"), std::string::npos) << error;
  error = loadError("vtr_world_typo3.yaml",
                    "vtr_world: 1\nroute: {waypoints: [[0,0],[5,0]]}\n"
                    "objects: [{type: rock, centre: [2, 2], raduis: 0.5}]\n");
  EXPECT_NE(error.find("objects[0].raduis: unknown key"), std::string::npos) << error;
  // Seen fixing the same in rig files (fuzz/rig_file.cpp): a complex key was "bad conversion".
  error = loadError("vtr_world_typo4.yaml",
                    "vtr_world: 1\nroute: {waypoints: [[0,0],[5,0]]}\nterrain: {? [a]: 1}\n");
  EXPECT_NE(error.find("vtr_world_typo4.yaml: terrain.?: a key must be a plain name"),
            std::string::npos)
      << error;
}

TEST(WorldFile, ASecondYamlDocumentIsRefused) {
  const std::string error = loadError(
      "vtr_world_two_documents.yaml",
      "vtr_world: 1\nroute: {waypoints: [[0,0],[5,0]]}\n---\nroute: {waypoints: [[0,0]]}\n");
  EXPECT_NE(error.find("vtr_world_two_documents.yaml: holds 2 YAML documents (the second starts "
                       "at line 3, '---'); vtr reads one"),
            std::string::npos)
      << error;
}

TEST(WorldFile, FifosDevicesAndHugeFilesAreRefusedWithoutReadingThem) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("vtr_world_limits_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto errorOf = [](const std::string& file) -> std::string {
    try {
      loadWorldFile(file);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const std::string fifo = (dir / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo), fifo + ": is a FIFO, not a regular world file");
  EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: is a character device, not a regular world file");
  const std::string big = (dir / "big.yaml").string();
  std::ofstream(big) << "# " << std::string(std::size_t{1} << 20, 'x') << "\n";
  EXPECT_EQ(errorOf(big),
            big + ": world file is 1048579 bytes, more than the cap of 1048576 " + "bytes (1 MiB)");
  EXPECT_EQ(errorOf((dir / "none.yaml").string()),
            (dir / "none.yaml").string() + ": world file not found");
  std::filesystem::remove_all(dir);
}

TEST(RouteGenerator, LengthAndSeedAreHonoured) {
  const World a(loadWorld("generated:500:3"));
  const World b(loadWorld("generated:500:3"));
  const World c(loadWorld("generated:500:4"));
  EXPECT_NEAR(a.route().length(), 500.0, 25.0);
  EXPECT_EQ(a.route().points().back().x, b.route().points().back().x);
  EXPECT_NE(a.route().points().back().x, c.route().points().back().x);
  double max_tilt = 0.0;
  for (const AttitudeSample& s : attitudeAlongRoute(a, RoverConfig{}, 0.25))
    max_tilt = std::max({max_tilt, std::abs(s.pitch), std::abs(s.roll)});
  EXPECT_GT(max_tilt, 10.0 * kDeg);
  EXPECT_LT(max_tilt, 30.0 * kDeg);
}

TEST(Route, ProjectionGivesArcLengthAndSignedLateralOffset) {
  const Route route({{0, 0}, {10, 0}, {20, 0}});
  EXPECT_NEAR(route.length(), 20.0, 1e-6);
  const RouteProjection left = route.project(7.0, 0.4);
  EXPECT_NEAR(left.s, 7.0, 1e-6);
  EXPECT_NEAR(left.lateral, 0.4, 1e-6);
  EXPECT_NEAR(route.project(12.0, -0.3).lateral, -0.3, 1e-6);
  EXPECT_NEAR(route.at(12.5).x, 12.5, 1e-6);
}

}  // namespace
}  // namespace vtr::sim
