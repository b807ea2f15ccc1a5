// Real images, open loop (issue 5's acceptance check): a map taught from the
// even frames of the shared KITTI raw sequence 2011_09_26_drive_0001 localizes
// the odd frames, as recorded and with their brightness cut by 40%: at least
// 95% of frames localized, median position error against the RTK ground truth
// at most 0.2 m. Errors are measured two ways:
//  * local (asserted <= 0.2 m): the localized T_m_c against the ground-truth
//    pose of the camera relative to the submap's anchor frame m (the teach
//    frame where m sits): the localization error itself;
//  * global (printed, and bounded by the map's drift + 0.1 m): the pose carried
//    on, T_o_c = T_o_m T_m_c, against the ground-truth camera pose relative to
//    frame 0. This includes the teach odometry's own drift in T_o_m (median
//    ~0.2 m over this 107 m sequence taught at 2 m steps), which no
//    localization against that map can remove.
#include <gtest/gtest.h>

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "vtr/localization/testing/kitti_open_loop.hpp"

namespace vtr::localization {
namespace {

using namespace vtr::localization::testing;

const std::filesystem::path kDir =
    std::filesystem::path(VTR_SHARED_DATA_DIR) / "kitti-raw-2011_09_26_drive_0001";

struct Figures {
  double localized_share = 0.0;
  std::vector<double> global_m, local_m, ms;
};

Figures evaluate(const io::StereoDataset& data, const Submaps& submaps,
                 const std::vector<RepeatFrame>& frames) {
  const auto gt = data.groundTruth();
  const geometry::Transform T_c0_w = gt->T_w_c.at(0)->inverse();
  Figures f;
  int localized = 0;
  for (const RepeatFrame& rf : frames) {
    f.ms.push_back(rf.result.time_ms);
    const auto& T_w_c = gt->T_w_c.at(rf.dataset_index);
    if (!T_w_c) continue;
    f.global_m.push_back(((T_c0_w * *T_w_c).translation() - rf.T_o_c.translation()).norm());
    if (!rf.result.localized) continue;
    ++localized;
    const map::Submap& s = *submaps[rf.submap];
    const auto& T_w_m = gt->T_w_c.at(2 * static_cast<std::size_t>(s.reference.front().frame_index));
    if (T_w_m)
      f.local_m.push_back(
          ((T_w_m->inverse() * *T_w_c).translation() - rf.result.T_m_c.translation()).norm());
  }
  f.localized_share = frames.empty() ? 0.0 : double(localized) / double(frames.size());
  return f;
}

// Position error of each submap's anchor T_o_m (the teach odometry's drift).
std::vector<double> teachDrift(const io::StereoDataset& data, const Submaps& submaps) {
  const auto gt = data.groundTruth();
  const geometry::Transform T_c0_w = gt->T_w_c.at(0)->inverse();
  std::vector<double> out;
  for (const auto& s : submaps) {
    const auto& T_w_m =
        gt->T_w_c.at(2 * static_cast<std::size_t>(s->reference.front().frame_index));
    if (T_w_m) out.push_back(((T_c0_w * *T_w_m).translation() - s->T_o_m.translation()).norm());
  }
  return out;
}

void print(const char* name, const Figures& f, const std::vector<RepeatFrame>& frames) {
  double inliers = 0, matches = 0, candidates = 0, rms = 0;
  for (const RepeatFrame& rf : frames) {
    inliers += rf.result.inliers;
    matches += rf.result.matches;
    candidates += rf.result.candidates;
    rms += rf.result.rms_px;
  }
  const double n = double(std::max<std::size_t>(1, frames.size()));
  std::cout << std::fixed << std::setprecision(3) << "[" << name << "] frames " << frames.size()
            << ", localized " << 100.0 * f.localized_share << " %, mean candidates "
            << candidates / n << " matches " << matches / n << " inliers " << inliers / n
            << " rms px " << rms / n << "\n  global error m: median " << percentile(f.global_m, 0.5)
            << " p95 " << percentile(f.global_m, 0.95) << " max " << percentile(f.global_m, 1.0)
            << "\n  local error m:  median " << percentile(f.local_m, 0.5) << " p95 "
            << percentile(f.local_m, 0.95) << " max " << percentile(f.local_m, 1.0)
            << "\n  localize ms: median " << percentile(f.ms, 0.5) << " p95 "
            << percentile(f.ms, 0.95) << "\n";
  for (const RepeatFrame& rf : frames)
    if (!rf.result.localized)
      std::cout << "  frame " << rf.dataset_index << " not localized: " << rf.result.reason << "\n";
}

class KittiLocalization : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(kDir)) return;
    data_ = io::openDataset(kDir).release();
    submaps_ = new Submaps(teachEveryOther(*data_));
  }
  static void TearDownTestSuite() {
    delete submaps_;
    delete data_;
  }
  void SetUp() override {
    if (!data_) GTEST_SKIP() << "shared data not found at " << kDir;
  }
  void check(const char* name, double gain) {
    ASSERT_TRUE(data_->groundTruth().has_value());
    ASSERT_GE(submaps_->size(), 10u);
    RepeatOptions options;
    options.gain = gain;
    const std::vector<RepeatFrame> frames = repeatOpenLoop(*data_, *submaps_, options);
    const Figures f = evaluate(*data_, *submaps_, frames);
    print(name, f, frames);
    const std::vector<double> drift = teachDrift(*data_, *submaps_);
    std::cout << "  teach map anchors T_o_m vs ground truth, m: median " << percentile(drift, 0.5)
              << " max " << percentile(drift, 1.0) << " (" << submaps_->size() << " submaps)\n";
    EXPECT_EQ(frames.size(), data_->size() / 2);
    EXPECT_GE(f.localized_share, 0.95);
    // The acceptance figure: the localization error against ground truth.
    EXPECT_LE(percentile(f.local_m, 0.5), 0.2);
    EXPECT_LE(percentile(f.local_m, 0.95), 0.2);
    // Against ground truth from frame 0, the map's own drift adds in (its
    // anchors are ~0.2 m off at the median here): localization may add at most 0.1 m.
    EXPECT_LE(percentile(f.global_m, 0.5), percentile(drift, 0.5) + 0.1);
  }
  static inline io::StereoDataset* data_ = nullptr;
  static inline Submaps* submaps_ = nullptr;
};

TEST_F(KittiLocalization, OddFramesLocalizeAgainstMapOfEvenFrames) { check("as recorded", 1.0); }

TEST_F(KittiLocalization, OddFramesWithBrightnessCutBy40Percent) { check("brightness x0.6", 0.6); }

// A dropout: frames 41..49 are black. They are not localized (the pose is
// carried on by VO's prediction), and the first frame after relocalizes.
TEST_F(KittiLocalization, RelocalizesAfterADropout) {
  RepeatOptions options;
  options.blackout_begin = 41;
  options.blackout_end = 50;
  const std::vector<RepeatFrame> frames = repeatOpenLoop(*data_, *submaps_, options);
  const Figures f = evaluate(*data_, *submaps_, frames);
  print("dropout 41-49", f, frames);
  for (const RepeatFrame& rf : frames) {
    if (rf.dataset_index >= 41 && rf.dataset_index < 50) {
      EXPECT_FALSE(rf.result.localized) << rf.dataset_index;
      EXPECT_EQ(rf.result.reason, "empty frame (no features)");
    } else {
      EXPECT_TRUE(rf.result.localized) << rf.dataset_index << ": " << rf.result.reason;
    }
    if (rf.dataset_index == 51)
      std::cout << "  frame 51 relocalized after 10 m on VO alone: correction "
                << rf.result.correction_m << " m, " << rf.result.correction_deg << " deg, "
                << rf.result.inliers << " inliers\n";
  }
  EXPECT_LE(percentile(f.local_m, 0.5), 0.2);
}

}  // namespace
}  // namespace vtr::localization
