// Appearance changes are switchable, seeded, and change what they should.
#include "vtr/sim/appearance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vtr/sim/route.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::sim {
namespace {

TEST(Appearance, ParsesChangeListsAndRejectsUnknownNames) {
  const AppearanceConfig c = parseChanges("lighting,blur,lowlight", 3);
  EXPECT_TRUE(c.lighting);
  EXPECT_TRUE(c.blur);
  EXPECT_TRUE(c.low_light);
  EXPECT_FALSE(c.gravel);
  EXPECT_FALSE(c.objects);
  EXPECT_EQ(c.seed, 3u);
  EXPECT_FALSE(parseChanges("none", 1).lighting);
  EXPECT_THROW(parseChanges("lighting,fog", 1), std::invalid_argument);
}

TEST(Appearance, ObjectsMoveOnlyWhenAskedAndOnlyMovableOnes) {
  const WorldSpec spec = loadWorld("paper-route");
  AppearanceConfig changes;
  changes.seed = 5;
  const WorldSpec same = applyAppearance(spec, changes);
  changes.objects = true;
  const WorldSpec moved = applyAppearance(spec, changes);
  const WorldSpec moved_again = applyAppearance(spec, changes);
  int n_moved = 0;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    EXPECT_EQ(same.objects[i].centre, spec.objects[i].centre);
    EXPECT_EQ(moved.objects[i].centre, moved_again.objects[i].centre);
    const double d = (moved.objects[i].centre - spec.objects[i].centre).norm();
    if (!spec.objects[i].movable) {
      EXPECT_EQ(d, 0.0);
    }
    if (d > 0.0) ++n_moved;
    EXPECT_LE(d, 0.3 * std::sqrt(2.0) + 1e-9);
  }
  EXPECT_GT(n_moved, 5);
}

// "gravel" re-lays only a band along the route inside the gravel regions, in patches
// with their own shifts; "gravel-all" the whole regions.
TEST(Appearance, GravelIsDisturbedAlongTheDrivenTrackOnly) {
  const WorldSpec spec = loadWorld("paper-route");
  const Route route(spec.route_waypoints);
  AppearanceConfig changes = parseChanges("gravel", 4);
  const GravelDisturbance d;
  const std::vector<TextureShift> band = gravelShifts(spec, changes, d);
  double band_area = 0.0;
  ASSERT_GE(band.size(), 15u);  // paper-route: ~25 m + ~20 m of route on gravel, 2 m patches
  for (const TextureShift& t : band) {
    const double cx = 0.5 * (t.x_min + t.x_max), cy = 0.5 * (t.y_min + t.y_max);
    EXPECT_LT(std::abs(route.project(cx, cy).lateral), 1.0) << cx << ", " << cy;
    EXPECT_LE(t.x_max - t.x_min, d.patch_length + 2.0 * d.track_half_width + 1e-9);
    EXPECT_LE(t.y_max - t.y_min, d.patch_length + 2.0 * d.track_half_width + 1e-9);
    const double m = std::hypot(t.dx, t.dy);
    EXPECT_GE(m, d.min_shift - 1e-9);
    EXPECT_LE(m, d.max_shift + 1e-9);
    band_area += (t.x_max - t.x_min) * (t.y_max - t.y_min);
  }
  double region_area = 0.0;
  for (const MaterialRegion& r : spec.gravel_regions) region_area += (r.max - r.min).prod();
  EXPECT_LT(band_area, 0.3 * region_area);
  EXPECT_NE(band[0].dx, band[1].dx);  // each patch its own shift
  EXPECT_TRUE(gravelShifts(spec, parseChanges("none", 4)).empty());
  changes = parseChanges("gravel-all", 4);
  EXPECT_EQ(gravelShifts(spec, changes).size(), spec.gravel_regions.size());
}

TEST(Appearance, LightingGravelAndBlurChangeTheImages) {
  auto render = [](const std::string& list, double v) {
    SimulatorConfig config;
    config.renderer.texture_size = 1024;
    config.appearance = parseChanges(list, 2);
    Simulator sim(loadWorld("paper-route"), config);
    sim.placeAtStart({74.0, 0.0, 0.0});                     // outdoors, gravel region, in sunlight
    for (int i = 0; i < 15; ++i) sim.advance(v, 0.0, 0.1);  // up to speed
    return sim.step(v, 0.0, 0.1).pair.left;
  };
  const cv::Mat base = render("none", 0.0);
  EXPECT_EQ(cv::norm(base, render("none", 0.0), cv::NORM_INF), 0.0);
  const double lighting = cv::norm(base, render("lighting", 0.0), cv::NORM_L1) / base.total();
  const double gravel = cv::norm(base, render("gravel", 0.0), cv::NORM_L1) / base.total();
  const double dark = cv::mean(render("lowlight", 0.0))[0] / cv::mean(base)[0];
  EXPECT_GT(lighting, 3.0);  // mean absolute change in gray levels
  EXPECT_GT(gravel, 3.0);
  EXPECT_LT(dark, 0.7);
  // Blur: standing still it changes nothing but noise; driving it smooths.
  const cv::Mat moving = render("none", 1.5);
  const cv::Mat blurred = render("blur", 1.5);
  if (const char* dir = std::getenv("VTR_SIM_TEST_OUT")) {
    cv::imwrite(std::string(dir) + "/sharp.png", moving);
    cv::imwrite(std::string(dir) + "/blurred.png", blurred);
  }
  cv::Mat gx_sharp, gx_blur;
  cv::Sobel(moving, gx_sharp, CV_32F, 1, 0);
  cv::Sobel(blurred, gx_blur, CV_32F, 1, 0);
  EXPECT_LT(cv::norm(gx_blur, cv::NORM_L1), 0.9 * cv::norm(gx_sharp, cv::NORM_L1));
}

}  // namespace
}  // namespace vtr::sim
