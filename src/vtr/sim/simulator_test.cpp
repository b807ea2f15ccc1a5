// The simulator closed loop on paper-route: the teach pilot drives the whole
// route, the images carry trackable texture, and runs are reproducible.
#include "vtr/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vtr/geometry/rotations.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

SimulatorConfig testConfig() {
  SimulatorConfig c;
  c.renderer.texture_size = 2048;
  return c;
}

Simulator& paperRoute() {
  static Simulator sim(loadWorld("paper-route"), testConfig());
  return sim;
}

TEST(Simulator, TeachPilotDrivesPaperRouteEndToEnd) {
  Simulator& sim = paperRoute();
  sim.placeAtStart();
  TeachPilot pilot(sim.route());
  double max_pitch = 0.0, max_roll = 0.0, max_lateral = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const PilotCommand cmd = pilot.command(sim.state(), 0.05);
    if (cmd.done) break;
    sim.advance(cmd.v, cmd.omega, 0.05);
    const auto ypr = geometry::toYawPitchRoll(sim.vehiclePose().linear());
    max_pitch = std::max(max_pitch, std::abs(ypr.pitch));
    max_roll = std::max(max_roll, std::abs(ypr.roll));
    max_lateral =
        std::max(max_lateral, std::abs(sim.route().project(sim.state().x, sim.state().y).lateral));
  }
  EXPECT_GT(pilot.progress(), sim.route().length() - 0.5);
  EXPECT_GE(max_pitch, 25.0 * kDeg);
  EXPECT_GE(max_roll, 25.0 * kDeg);
  EXPECT_LT(max_lateral, 0.35);  // weaving, not wandering: corridor half-width is 1 m
  const double speed = sim.route().length() / sim.time();
  EXPECT_NEAR(speed, 0.5, 0.1);
}

TEST(Simulator, ImagesHavePlentyOfWellSpreadOrbCorners) {
  Simulator& sim = paperRoute();
  auto orb = cv::ORB::create(2000);
  const char* out = std::getenv("VTR_SIM_TEST_OUT");
  for (double s : {1.0, 10.0, 25.0, 38.0, 56.0, 75.0, 92.0, 104.0, 115.0}) {
    sim.placeAtStart({s, 0.0, 0.0});
    const StepResult r = sim.render();
    for (const cv::Mat& image : {r.pair.left, r.pair.right}) {
      std::vector<cv::KeyPoint> keypoints;
      orb->detect(image, keypoints);
      int quadrants[4] = {0, 0, 0, 0};
      for (const auto& k : keypoints)
        ++quadrants[(k.pt.x > image.cols / 2 ? 1 : 0) + (k.pt.y > image.rows / 2 ? 2 : 0)];
      EXPECT_GT(keypoints.size(), 500u) << "at s = " << s;
      EXPECT_GT(*std::min_element(quadrants + 2, quadrants + 4), 50) << "at s = " << s;
    }
    if (out)
      cv::imwrite(std::string(out) + "/frame_" + std::to_string(int(s)) + ".png", r.pair.left);
  }
}

TEST(Simulator, StartOffsetIsAppliedAndRunsRepeat) {
  Simulator& sim = paperRoute();
  sim.placeAtStart({20.0, 0.3, 5.0 * kDeg});
  const RouteProjection p = sim.route().project(sim.state().x, sim.state().y);
  EXPECT_NEAR(p.lateral, 0.3, 1e-3);
  EXPECT_NEAR(std::remainder(sim.state().yaw - p.heading, 2 * M_PI), 5.0 * kDeg, 0.3 * kDeg);
  // Two fresh simulators with the same seed give the same poses and images.
  auto run = [](std::uint64_t seed) {
    SimulatorConfig config = testConfig();
    config.seed = seed;
    Simulator s(loadWorld("paper-route"), config);
    s.placeAtStart({20.0, 0.3, 5.0 * kDeg});
    s.step(0.5, 0.1, 0.1);
    return s.step(0.5, 0.1, 0.1);
  };
  const StepResult a = run(9);
  const StepResult b = run(9);
  const StepResult c = run(10);
  EXPECT_TRUE((a.T_w_c.matrix() - b.T_w_c.matrix()).isZero(0.0));
  EXPECT_EQ(cv::norm(a.pair.left, b.pair.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.pair.right, b.pair.right, cv::NORM_INF), 0.0);
  EXPECT_NEAR(a.pair.stamp, 0.2, 1e-12);
  EXPECT_GT((a.T_w_c.translation() - c.T_w_c.translation()).norm(), 0.0);  // slip is seeded
  EXPECT_LT((a.T_w_c.translation() - c.T_w_c.translation()).norm(), 0.01);
}

}  // namespace
}  // namespace vtr::sim
