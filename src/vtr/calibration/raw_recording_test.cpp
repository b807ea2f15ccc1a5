// A recording written raw and read through its rig file gives the same
// odometry as the rectified original:
//
//   * simulator: the first 6 m of paper-route rendered rectified, distorted
//     into the raw cameras of config/rig-sim-raw.yaml (barrel distortion,
//     cameras ~0.6 deg off), written raw, read back through rig.yaml;
//   * EuRoC V1_01 micro: its raw images and calibration as a vtr-layout
//     recording with a raw rig file, against the EuRoC reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "vtr/calibration/testing/euroc_raw.hpp"
#include "vtr/io/rig_file.hpp"
#include "vtr/io/test_folder.hpp"
#include "vtr/io/vtr_dataset.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::calibration {
namespace {

namespace fs = std::filesystem;

std::vector<geometry::Transform> odometry(const io::StereoDataset& dataset) {
  vision::StereoExtractor extractor(dataset.rig());
  odometry::VisualOdometry vo(dataset.rig());
  std::vector<geometry::Transform> poses;
  for (std::size_t i = 0; i < dataset.size(); ++i) {
    const camera::StereoPair images = dataset.load(i);
    poses.push_back(vo.process(extractor.extract(images.left, images.right, images.stamp)).T_o_c);
  }
  return poses;
}

double pathLength(const std::vector<geometry::Transform>& poses) {
  double length = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    length += (poses[i].translation() - poses[i - 1].translation()).norm();
  return length;
}

double largestGap(const std::vector<geometry::Transform>& a,
                  const std::vector<geometry::Transform>& b) {
  double gap = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    gap = std::max(gap, (a[i].translation() - b[i].translation()).norm());
  return gap;
}

/// Drives the teach pilot for `metres`, writing each frame rectified and raw.
void recordBoth(const fs::path& rectified_dir, const fs::path& raw_dir, double metres) {
  io::RigFile raw_rig = io::readRigFile(std::string(VTR_SOURCE_DIR) + "/config/rig-sim-raw.yaml");
  sim::SimulatorConfig config;
  config.camera.rig = raw_rig.rig;
  sim::Simulator sim(sim::loadWorld("paper-route"), config);
  sim::TeachPilot pilot(sim.route());
  raw_rig.T_v_c = sim.camera().T_v_c;
  io::VtrDatasetWriter rectified(rectified_dir, io::RigFile(raw_rig.rig, raw_rig.T_v_c));
  io::VtrDatasetWriter raw(raw_dir, raw_rig);
  const camera::StereoRemap to_raw = camera::distortMaps(*raw_rig.raw, raw_rig.rig);
  constexpr double kDt = 0.1;
  for (bool done = false; !done;) {
    const sim::StepResult r = sim.render();
    rectified.add(r.pair.left, r.pair.right, r.pair.stamp, r.T_w_c);
    cv::Mat left, right;
    to_raw.apply(r.pair.left, r.pair.right, &left, &right);
    raw.add(left, right, r.pair.stamp, r.T_w_c);
    for (int k = 0; k < 5 && !done; ++k) {
      const sim::PilotCommand c = pilot.command(sim.state(), kDt / 5);
      done = c.done || pilot.progress() >= metres;
      sim.advance(c.v, c.omega, kDt / 5);
    }
  }
  rectified.finish();
  raw.finish();
}

TEST(RawRecording, SimulatorRawImagesGiveTheSameOdometry) {
  io::testing::TestFolder rectified_dir("rect"), raw_dir("raw");
  recordBoth(rectified_dir.path(), raw_dir.path(), 6.0);
  const auto rectified = io::openDataset(rectified_dir.path());
  const auto raw = io::openDataset(raw_dir.path());
  ASSERT_EQ(raw->size(), rectified->size());
  EXPECT_TRUE(camera::sameRig(raw->rig(), rectified->rig(), 1e-12));
  const auto a = odometry(*rectified);
  const auto b = odometry(*raw);
  const auto gt = rectified->groundTruth();
  ASSERT_TRUE(gt.has_value());
  std::vector<geometry::Transform> truth;
  for (const auto& T : gt->T_w_c) truth.push_back(gt->T_w_c.front()->inverse() * *T);
  const double length = pathLength(truth);
  const double gap = largestGap(a, b);
  const double error_a = (a.back().translation() - truth.back().translation()).norm();
  const double error_b = (b.back().translation() - truth.back().translation()).norm();
  std::cout << a.size() << " frames, " << length
            << " m: raw vs rectified odometry differ by at most " << gap << " m ("
            << 100.0 * gap / length << " %); final error against ground truth " << error_a
            << " m rectified, " << error_b << " m raw\n";
  EXPECT_GT(length, 5.0);
  EXPECT_LT(gap / length, 0.005);
  EXPECT_LT(error_b, error_a + 0.01 * length);
}

TEST(RawRecording, EurocAsARawVtrRecordingMatchesTheEurocReader) {
  const auto reference = io::openDataset(testing::eurocMicro());
  io::testing::TestFolder dir("euroc_raw");
  testing::writeEurocAsRaw(dir.path());
  const auto raw = io::openDataset(dir.path());
  ASSERT_EQ(raw->size(), reference->size());
  EXPECT_TRUE(camera::sameRig(raw->rig(), reference->rig(), 1e-12));
  EXPECT_EQ(cv::norm(raw->load(40).right, reference->load(40).right, cv::NORM_INF), 0.0);
  const double gap = largestGap(odometry(*raw), odometry(*reference));
  std::cout << "EuRoC through a raw rig file: odometry differs by " << gap << " m\n";
  EXPECT_LT(gap, 1e-9);
}

}  // namespace
}  // namespace vtr::calibration
