#include "vtr/io/euroc_dataset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;
const std::string kEuroc = testing::sharedData("euroc-V1_01_easy-micro");

/// Median |dy| of ORB matches between left and right that have a plausible disparity.
double medianRowDifference(const cv::Mat& left, const cv::Mat& right, std::size_t* count) {
  auto orb = cv::ORB::create(1500);
  std::vector<cv::KeyPoint> kl, kr;
  cv::Mat dl, dr;
  orb->detectAndCompute(left, cv::noArray(), kl, dl);
  orb->detectAndCompute(right, cv::noArray(), kr, dr);
  cv::BFMatcher matcher(cv::NORM_HAMMING, true);
  std::vector<cv::DMatch> matches;
  matcher.match(dl, dr, matches);
  std::vector<cv::Point2f> pl, pr;
  for (const cv::DMatch& m : matches) {
    const cv::Point2f a = kl[static_cast<std::size_t>(m.queryIdx)].pt;
    const cv::Point2f b = kr[static_cast<std::size_t>(m.trainIdx)].pt;
    const double disparity = a.x - b.x;
    if (m.distance < 40 && disparity > 0 && disparity < 120 && std::abs(a.y - b.y) < 20) {
      pl.push_back(a);
      pr.push_back(b);
    }
  }
  // Sub-pixel corner positions, so that |dy| is not quantised to ORB's grid.
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  if (!pl.empty()) {
    cv::cornerSubPix(left, pl, {4, 4}, {-1, -1}, stop);
    cv::cornerSubPix(right, pr, {4, 4}, {-1, -1}, stop);
  }
  std::vector<double> dy;
  for (std::size_t k = 0; k < pl.size(); ++k) dy.push_back(std::abs(pl[k].y - pr[k].y));
  *count = dy.size();
  if (dy.empty()) return 1e9;
  std::nth_element(dy.begin(), dy.begin() + static_cast<long>(dy.size() / 2), dy.end());
  return dy[dy.size() / 2];
}

TEST(EurocDataset, OpensRectifiedRig) {
  const auto ds = openDataset(kEuroc);
  EXPECT_EQ(ds->layout(), "euroc");
  ASSERT_EQ(ds->size(), 95u);
  EXPECT_EQ(ds->rig().width, 752);
  EXPECT_EQ(ds->rig().height, 480);
  EXPECT_NEAR(ds->rig().baseline, 0.1101, 1e-3);  // |t| between cam0 and cam1 T_BS
  EXPECT_DOUBLE_EQ(ds->rig().fx, ds->rig().fy);
  EXPECT_GT(ds->rig().fx, 350.0);
  EXPECT_LT(ds->rig().fx, 460.0);
  EXPECT_FALSE(ds->T_v_c().has_value());
  std::cout << "rectified rig: f " << ds->rig().fx << " cx " << ds->rig().cx << " cy "
            << ds->rig().cy << " b " << ds->rig().baseline << "\n";
  EXPECT_NEAR(ds->timestamp(0), 1403715273.262143, 1e-5);
  EXPECT_NEAR(ds->timestamp(1) - ds->timestamp(0), 0.05, 1e-6);
}

TEST(EurocDataset, RectifiedMatchesLieOnTheSameRow) {
  const auto ds = openDataset(kEuroc);
  for (std::size_t i : {0u, 60u}) {
    const camera::StereoPair images = ds->load(i);
    ASSERT_EQ(images.left.size(), cv::Size(752, 480));
    ASSERT_EQ(images.left.type(), CV_8UC1);
    std::size_t count = 0;
    const double dy = medianRowDifference(images.left, images.right, &count);
    EXPECT_GT(count, 100u) << "frame " << i;
    EXPECT_LT(dy, 0.25) << "frame " << i;
    std::cout << "frame " << i << ": " << count << " matches, median |dy| " << dy << " px\n";
  }
  // The raw (unrectified) pair is visibly off by rows: the remap is needed.
  const std::string frame = "/data/1403715273262142976.png";
  const cv::Mat raw_left = cv::imread(kEuroc + "/mav0/cam0" + frame, cv::IMREAD_GRAYSCALE);
  const cv::Mat raw_right = cv::imread(kEuroc + "/mav0/cam1" + frame, cv::IMREAD_GRAYSCALE);
  std::size_t count = 0;
  const double raw_dy = medianRowDifference(raw_left, raw_right, &count);
  std::cout << "raw frame 0: " << count << " matches, median |dy| " << raw_dy << " px\n";
  EXPECT_GT(raw_dy, 1.0);
}

TEST(EurocDataset, GroundTruthStartsLateAndIsRigid) {
  const auto gt = openDataset(kEuroc)->groundTruth();
  ASSERT_TRUE(gt.has_value());
  ASSERT_EQ(gt->T_w_c.size(), 95u);
  EXPECT_FALSE(gt->translation_only);
  // Vicon starts at 274.302 s, 1.04 s after the first image at 273.262 s.
  const auto first =
      std::find_if(gt->T_w_c.begin(), gt->T_w_c.end(), [](const auto& T) { return T.has_value(); });
  EXPECT_EQ(first - gt->T_w_c.begin(), 21);
  EXPECT_EQ(std::count_if(gt->T_w_c.begin(), gt->T_w_c.end(),
                          [](const auto& T) { return T.has_value(); }),
            74);
  const Eigen::Matrix3d C = gt->T_w_c.back()->linear();
  EXPECT_LT((C * C.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

TEST(EurocDataset, MissingRightEntryIsAMismatch) {
  testing::TestFolder dir("euroc");
  const fs::path mav = dir.path() / "mav0";
  for (const char* cam : {"cam0", "cam1"}) {
    fs::create_directories(mav / cam / "data");
    fs::copy_file(kEuroc + "/mav0/" + cam + "/sensor.yaml", mav / cam / "sensor.yaml");
  }
  testing::writeText(mav / "cam0/data.csv", "#t,f\n1,1.png\n2,2.png\n");
  testing::writeText(mav / "cam1/data.csv", "#t,f\n1,1.png\n");
  try {
    openDataset(dir.path());
    FAIL() << "expected DatasetError";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("cam1/data.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mismatch"), std::string::npos) << e.what();
  }
}

TEST(EurocDataset, AnImageNameTooLongForTheSystemIsADatasetError) {
  // Found by the euroc_dataset fuzz target: std::filesystem threw "File name too long".
  testing::TestFolder dir("euroc");
  const fs::path mav = dir.path() / "mav0";
  const std::string name(300, 'a');
  for (const char* cam : {"cam0", "cam1"}) {
    fs::create_directories(mav / cam / "data");
    fs::copy_file(kEuroc + "/mav0/" + cam + "/sensor.yaml", mav / cam / "sensor.yaml");
    testing::writeText(mav / cam / "data.csv", "#t,f\n1," + name + ".png\n");
  }
  try {
    const auto dataset = openDataset(dir.path());
    dataset->load(0);
    FAIL() << "expected DatasetError";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find(name + ".png: cannot look up the left frame file"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("File name too long"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtr::io
