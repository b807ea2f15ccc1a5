// A drift series is reproducible from its seed, starts at the teach appearance and
// moves step by step to dusk: the sun sinks, gravel is re-laid more each pass, movable
// objects wander further.
#include "vtr/sim/appearance_series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "vtr/sim/simulator.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::sim {
namespace {

bool sameShifts(const std::vector<TextureShift>& a, const std::vector<TextureShift>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].x_min != b[i].x_min || a[i].y_min != b[i].y_min || a[i].x_max != b[i].x_max ||
        a[i].y_max != b[i].y_max || a[i].dx != b[i].dx || a[i].dy != b[i].dy)
      return false;
  }
  return true;
}

bool samePass(const AppearanceConfig& a, const AppearanceConfig& b) {
  return a.sun == b.sun && a.object_moves == b.object_moves &&
         sameShifts(a.gravel_laid, b.gravel_laid) && a.lighting == b.lighting &&
         a.gravel == b.gravel && a.objects == b.objects;
}

DriftSeriesConfig eightPasses(std::uint64_t seed) {
  DriftSeriesConfig c;
  c.passes = 8;
  c.seed = seed;
  return c;
}

TEST(AppearanceSeries, IsReproducibleFromItsSeedAndStartsAtTheTeach) {
  const WorldSpec world = loadWorld("paper-route");
  const std::vector<AppearanceConfig> a = driftSeries(world, eightPasses(3));
  const std::vector<AppearanceConfig> b = driftSeries(world, eightPasses(3));
  const std::vector<AppearanceConfig> other = driftSeries(world, eightPasses(4));
  ASSERT_EQ(a.size(), 9u);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(samePass(a[k], b[k])) << k;
  for (std::size_t k = 1; k < a.size(); ++k) EXPECT_FALSE(samePass(a[k], other[k])) << k;
  EXPECT_TRUE(samePass(a[0], AppearanceConfig{}));  // pass 0: the teach, nothing changed
  EXPECT_TRUE(samePass(driftPass(world, 5, eightPasses(3)), a[5]));
}

TEST(AppearanceSeries, TheSunSinksToDuskAndTheLightFalls) {
  const WorldSpec world = loadWorld("paper-route");  // sun at azimuth 35, elevation 55 deg
  const DriftSeriesConfig c = eightPasses(3);
  const std::vector<AppearanceConfig> series = driftSeries(world, c);
  double elevation = 55.0 + 1e-6, sun = 0.55 + 1e-9, ambient = 0.45 + 1e-9;
  for (int k = 1; k <= c.passes; ++k) {
    const SunSetting& s = *series[k].sun;
    EXPECT_LT(s.elevation_deg, elevation) << k;
    EXPECT_LT(s.sun, sun) << k;
    EXPECT_LT(s.ambient, ambient) << k;
    EXPECT_NEAR(s.azimuth_deg, 35.0 - 100.0 * k / c.passes, c.sun_jitter_deg + 1e-9) << k;
    elevation = s.elevation_deg;
    sun = s.sun;
    ambient = s.ambient;
  }
  EXPECT_NEAR(elevation, 9.0, 1e-9);
  EXPECT_NEAR(sun, 0.6 * 0.55, 1e-9);
  EXPECT_NEAR(ambient, 0.6 * 0.45, 1e-9);
}

TEST(AppearanceSeries, GravelIsReLaidMoreEachPassAndDiffersFromPassToPass) {
  const WorldSpec world = loadWorld("paper-route");
  const DriftSeriesConfig c = eightPasses(3);
  const std::vector<AppearanceConfig> series = driftSeries(world, c);
  GravelDisturbance d;
  d.track_half_width = c.last_half_width;
  const std::size_t patches = gravelTrackPatches(world, d).size();
  ASSERT_GE(patches, 15u);
  EXPECT_TRUE(series[0].gravel_laid.empty());
  EXPECT_GT(series[1].gravel_laid.size(), 0.1 * patches);  // ~30 % re-laid in pass 1
  EXPECT_LT(series[1].gravel_laid.size(), 0.6 * patches);
  EXPECT_EQ(series[8].gravel_laid.size(), patches);  // all of it by the last pass
  double area_first = 0.0, area_last = 0.0;
  for (const TextureShift& t : series[1].gravel_laid)
    area_first += (t.x_max - t.x_min) * (t.y_max - t.y_min);
  for (const TextureShift& t : series[8].gravel_laid)
    area_last += (t.x_max - t.x_min) * (t.y_max - t.y_min);
  EXPECT_GT(area_last, 3.0 * area_first);
  for (int k = 2; k <= c.passes; ++k) {
    EXPECT_GE(series[k].gravel_laid.size(), series[k - 1].gravel_laid.size()) << k;
    EXPECT_FALSE(sameShifts(series[k].gravel_laid, series[k - 1].gravel_laid)) << k;
  }
}

TEST(AppearanceSeries, MovableObjectsWanderFurtherEachPass) {
  const WorldSpec world = loadWorld("paper-route");
  const DriftSeriesConfig c = eightPasses(3);
  const std::vector<AppearanceConfig> series = driftSeries(world, c);
  std::size_t movable = 0;
  for (const Object& o : world.objects) movable += o.movable ? 1 : 0;
  ASSERT_GT(movable, 5u);
  for (int k = 1; k <= c.passes; ++k) {
    ASSERT_EQ(series[k].object_moves.size(), movable);
    const double step =
        c.first_object_step + (c.last_object_step - c.first_object_step) * (k - 1) / (c.passes - 1);
    for (std::size_t i = 0; i < movable; ++i) {
      const ObjectMove& m = series[k].object_moves[i];
      EXPECT_TRUE(world.objects[m.index].movable);
      const ObjectMove before = k > 1 ? series[k - 1].object_moves[i] : ObjectMove{};
      EXPECT_NEAR(std::hypot(m.dx - before.dx, m.dy - before.dy), step, 1e-9) << k;
    }
  }
  const WorldSpec last = applyAppearance(world, series[8]);
  double moved = 0.0;
  for (std::size_t i = 0; i < world.objects.size(); ++i)
    moved += (last.objects[i].centre - world.objects[i].centre).norm();
  EXPECT_GT(moved / movable, 0.3);  // mean drift by the last pass, metres
}

TEST(AppearanceSeries, BadConfigsAndMovesAreRefusedWithAReason) {
  const WorldSpec world = loadWorld("paper-route");
  DriftSeriesConfig c;
  c.passes = 0;
  EXPECT_THROW(driftSeries(world, c), std::invalid_argument);
  c.passes = 4;
  EXPECT_THROW(driftPass(world, 5, c), std::invalid_argument);
  c.first_relaid_fraction = 1.5;
  EXPECT_THROW(driftSeries(world, c), std::invalid_argument);
  AppearanceConfig bad;
  bad.object_moves.push_back({world.objects.size(), 1.0, 0.0, 0.0});
  try {
    applyAppearance(world, bad);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("paper-route"), std::string::npos) << e.what();
  }
}

// Pass 0 renders as the teach; later passes drift further from it and get darker.
TEST(AppearanceSeries, ImagesDriftAwayFromTheTeachAndDarken) {
  const WorldSpec world = loadWorld("paper-route");
  const std::vector<AppearanceConfig> series = driftSeries(world, eightPasses(3));
  auto render = [&](const AppearanceConfig& appearance) {
    SimulatorConfig config;
    config.renderer.texture_size = 512;
    config.appearance = appearance;
    Simulator sim(world, config);
    sim.placeAtStart({74.0, 0.0, 0.0});  // outdoors: gravel, objects, sunlight
    return sim.render().pair.left;
  };
  const cv::Mat teach = render(AppearanceConfig{});
  const cv::Mat pass0 = render(series[0]);
  const cv::Mat pass1 = render(series[1]);
  const cv::Mat pass8 = render(series[8]);
  if (const char* dir = std::getenv("VTR_SIM_TEST_OUT")) {
    cv::imwrite(std::string(dir) + "/drift_pass1.png", pass1);
    cv::imwrite(std::string(dir) + "/drift_pass8.png", pass8);
  }
  EXPECT_EQ(cv::norm(teach, pass0, cv::NORM_INF), 0.0);
  const double d1 = cv::norm(teach, pass1, cv::NORM_L1) / teach.total();
  const double d8 = cv::norm(teach, pass8, cv::NORM_L1) / teach.total();
  EXPECT_GT(d1, 1.0);  // mean absolute change, gray levels
  EXPECT_GT(d8, 2.0 * d1);
  EXPECT_LT(cv::mean(pass8)[0], 0.8 * cv::mean(teach)[0]);
}

}  // namespace
}  // namespace vtr::sim
