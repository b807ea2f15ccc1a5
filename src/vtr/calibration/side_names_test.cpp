#include "vtr/calibration/side_names.hpp"

#include <gtest/gtest.h>

#include "vtr/calibration/calibration_error.hpp"

namespace vtr::calibration {
namespace {

struct Style {
  const char* left;
  const char* right;
  const char* name;
};

// Every style pairs its left and right name to one key and names the pair.
TEST(SideNames, PairsNamesThatDifferOnlyByLeftAndRight) {
  const Style styles[] = {
      {"left01.jpg", "right01.jpg", "01"},          // OpenCV's stereo_calib sample
      {"0_left.jpg", "0_right.jpg", "0"},           // MRPT
      {"12_left.png", "12_right.png", "12"},        // MRPT
      {"left-0000.png", "right-0000.png", "0000"},  // ROS camera_calibration
      {"left_0007.png", "right_0007.png", "0007"},  //
      {"Left01.png", "Right01.png", "01"},          // capitalized
      {"LEFT_3.PNG", "RIGHT_3.PNG", "3"},           // shouting
      {"cam_left_0001.png", "cam_right_0001.png", "cam_0001"},
      {"frame0001_left.png", "frame0001_right.png", "frame0001"},
      {"frame-12-left.tif", "frame-12-right.tif", "frame-12"},
      {"imgLeft3.bmp", "imgRight3.bmp", "img3"},  // camelCase
      {"stereo.left.5.pgm", "stereo.right.5.pgm", "stereo.5"},
      {"leftcam01.png", "rightcam01.png", "cam01"},  // the old prefix rule still holds
      {"left.png", "right.png", "*.png"},            // nothing but the word
  };
  for (const Style& s : styles) {
    const auto l = sideOfFileName(s.left);
    const auto r = sideOfFileName(s.right);
    ASSERT_TRUE(l && r) << s.left << " / " << s.right;
    EXPECT_EQ(l->side, Side::kLeft) << s.left;
    EXPECT_EQ(r->side, Side::kRight) << s.right;
    EXPECT_EQ(l->key, r->key) << s.left << " / " << s.right;
    EXPECT_EQ(l->name, s.name) << s.left;
    EXPECT_EQ(r->name, s.name) << s.right;
    EXPECT_EQ(l->partner, s.right);
    EXPECT_EQ(r->partner, s.left);
  }
}

TEST(SideNames, DifferentNumbersOrExtensionsAreDifferentPairs) {
  EXPECT_NE(sideOfFileName("left01.png")->key, sideOfFileName("right02.png")->key);
  EXPECT_NE(sideOfFileName("left01.png")->key, sideOfFileName("right01.jpg")->key);
  EXPECT_NE(sideOfFileName("0_left.png")->key, sideOfFileName("right_0.png")->key);
  // Case does not matter for pairing.
  EXPECT_EQ(sideOfFileName("Left01.png")->key, sideOfFileName("right01.png")->key);
}

TEST(SideNames, WordsInsideOtherWordsAreNotSides) {
  for (const char* name : {"bright01.png", "BRIGHT01.png", "copyright.png", "board.png", "0001.png",
                           "aloeL.jpg", "aloeR.jpg", "cleft_3.png", "ost.yaml", ""}) {
    EXPECT_FALSE(sideOfFileName(name)) << name;
  }
  const auto bright = sideOfFileName("bright_left_2.png");  // "right" inside "bright"
  ASSERT_TRUE(bright);
  EXPECT_EQ(bright->side, Side::kLeft);
  EXPECT_EQ(bright->name, "bright_2");
}

TEST(SideNames, ANameSayingBothSidesIsRefusedNamingIt) {
  for (const char* name : {"left_right_01.png", "left01_left.png", "Right-to-Left.png"}) {
    try {
      sideOfFileName(name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const CalibrationError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string(name) +
                    ": the name says left or right more than once, so it is not clear which "
                    "camera took it; rename it (e.g. left01.png / right01.png)");
    }
  }
}

}  // namespace
}  // namespace vtr::calibration
