// End to end through the CLI as a user would run it: a simulator drive of the first 12 m of
// paper-route recorded twice (teach, and a repeat started 0.15 m to the left with other noise),
// each written into a bag as a stereo driver would (mono8 for the teach, bgr8 for the repeat,
// camera_info, /tf_static, ground truth as nav_msgs/Odometry); then `vtr teach --bag` and
// `vtr repeat --bag --teach-bag --truth`, whose localization error must be within bounds and
// equal to that of `vtr repeat --dataset` on the same recordings.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bag/testing/bag_writer.hpp"
#include "bag/testing/run_vtr.hpp"

namespace vtr::rosbag_io {
namespace {

using testing::RunResult;

// Bounds: measured on this drive (median 3.3 mm, p95 8.5 mm, max 10.2 mm, RMS 4.9 mm, 100 %
// of 152 frames localized; `vtr repeat --dataset` gives the same), with a margin of 3x.
constexpr double kMinLocalizedPercent = 95.0;
constexpr double kMaxErrorMedianM = 0.010;
constexpr double kMaxErrorP95M = 0.025;
constexpr double kMaxErrorMaxM = 0.030;
constexpr double kMaxErrorRmsM = 0.015;

nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

/// RMS of the error_m column of a localization log (frames with an error).
double rmsError(const std::filesystem::path& csv, std::size_t* count) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  double sum = 0.0;
  *count = 0;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (int column = 0; column <= 11 && std::getline(fields, field, ','); ++column) {
      if (column == 11 && !field.empty()) {
        sum += std::stod(field) * std::stod(field);
        ++*count;
      }
    }
  }
  return *count > 0 ? std::sqrt(sum / double(*count)) : NAN;
}

#define ASSERT_RAN(run) ASSERT_EQ((run).exit_code, 0) << "output:\n" << (run).output

TEST(BagCli, TeachFromOneBagLocalizeAnother) {
  const auto start = std::chrono::steady_clock::now();
  testing::TempFolder dir;
  const std::string record = "sim record --world paper-route --distance 12 --rate 10 --speed 0.8 ";
  ASSERT_RAN(testing::runVtr(record + "--seed 1 --out " + (dir / "teach").string(),
                             dir / "sim1.txt", 600));
  ASSERT_RAN(
      testing::runVtr(record + "--seed 2 --start-lateral 0.15 --out " + (dir / "repeat").string(),
                      dir / "sim2.txt", 600));
  testing::BagWriteOptions w;
  const std::size_t frames =
      testing::writeBag(*io::openDataset(dir / "teach"), dir / "teach.bag", w);
  EXPECT_GE(frames, 140u);
  EXPECT_LE(frames, 160u);
  w.encoding = "bgr8";
  testing::writeBag(*io::openDataset(dir / "repeat"), dir / "repeat.bag", w);

  const std::string topics = " --left /cam/left/image_rect --right /cam/right/image_rect";
  const std::string map = (dir / "maps" / "r.vtrmap").string();
  std::filesystem::create_directories(dir / "maps");
  const RunResult teach = testing::runVtr(
      "teach --bag " + (dir / "teach.bag").string() + topics + " --map " + map, dir / "t.txt");
  ASSERT_RAN(teach);
  EXPECT_NE(teach.output.find("submap"), std::string::npos) << teach.output;

  const RunResult repeat = testing::runVtr(
      "repeat --no-experience --map " + map + " --bag " + (dir / "repeat.bag").string() +
          " --teach-bag " + (dir / "teach.bag").string() + topics +
          " --truth /ground_truth --summary " + (dir / "bag.json").string() + " --log " +
          (dir / "bag.csv").string(),
      dir / "r.txt");
  ASSERT_RAN(repeat);
  EXPECT_NE(repeat.output.find("localization error vs ground truth"), std::string::npos)
      << repeat.output;
  const nlohmann::json bag = readJson(dir / "bag.json");
  std::size_t errors = 0;
  const double rms = rmsError(dir / "bag.csv", &errors);
  std::cout << "bag repeat: " << bag.dump() << ", rms " << rms << " m over " << errors
            << " frames\n";
  EXPECT_GE(bag["frames"].get<int>(), 140);
  EXPECT_GE(bag["localized_pct"].get<double>(), kMinLocalizedPercent);
  ASSERT_TRUE(bag.contains("error_median_m")) << bag.dump();
  EXPECT_LE(bag["error_median_m"].get<double>(), kMaxErrorMedianM);
  EXPECT_LE(bag["error_p95_m"].get<double>(), kMaxErrorP95M);
  EXPECT_LE(bag["error_max_m"].get<double>(), kMaxErrorMaxM);
  EXPECT_LE(rms, kMaxErrorRmsM);
  EXPECT_GE(double(errors), kMinLocalizedPercent / 100.0 * 140.0);

  // The same recordings as dataset folders, taught and localized the same way, give the same
  // figures (bgr8 -> gray is exact; only the stamps differ, by the bag's time origin).
  const std::string folder_map = (dir / "maps" / "d.vtrmap").string();
  ASSERT_RAN(testing::runVtr("teach --dataset " + (dir / "teach").string() + " --map " + folder_map,
                             dir / "dt.txt"));
  const RunResult folder = testing::runVtr(
      "repeat --no-experience --map " + folder_map + " --dataset " + (dir / "repeat").string() +
          " --teach-dataset " + (dir / "teach").string() + " --summary " +
          (dir / "dir.json").string() + " --log " + (dir / "dir.csv").string(),
      dir / "d.txt");
  ASSERT_RAN(folder);
  const nlohmann::json dataset = readJson(dir / "dir.json");
  std::cout << "dataset repeat: " << dataset.dump() << "\n";
  EXPECT_EQ(bag["frames"], dataset["frames"]);
  ASSERT_TRUE(dataset.contains("error_median_m")) << folder.output;
  EXPECT_NEAR(bag["localized_pct"].get<double>(), dataset["localized_pct"].get<double>(), 1.0);
  EXPECT_NEAR(bag["error_median_m"].get<double>(), dataset["error_median_m"].get<double>(), 0.002);
  EXPECT_NEAR(bag["error_p95_m"].get<double>(), dataset["error_p95_m"].get<double>(), 0.005);
  std::cout << "took "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s\n";
}

}  // namespace
}  // namespace vtr::rosbag_io
