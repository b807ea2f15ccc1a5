#pragma once
// Which camera a calibration image's file name says, and the name its partner shares: two
// names that differ only by the word left / right (any case) are a pair.
//
//   left01.jpg     right01.jpg       OpenCV's stereo_calib sample    pair "01"
//   0_left.jpg     0_right.jpg       MRPT                            pair "0"
//   left-0000.png  right-0000.png    ROS camera_calibration          pair "0000"
//   cam_Left_7.png cam_Right_7.png                                   pair "cam_7"
//   imgLeft3.bmp   imgRight3.bmp     camelCase                       pair "img3"
//
// The word counts at the start of the name, after a non-letter, or capitalized after a
// lower-case letter (camelCase); inside a word it does not ("bright01.png" is no right image).
// Single letters L / R are not read: "aloeL.jpg" could be anything.
#include <optional>
#include <string>

namespace vtr::calibration {

enum class Side { kLeft, kRight };

struct SideName {
  Side side = Side::kLeft;
  std::string key;      ///< the file name, lower case, with the side word taken out: the same
                        ///< for both images of a pair
  std::string name;     ///< the pair's name: the stem without the word and its separator
  std::string partner;  ///< the file name the other image would have ("right01.jpg")
};

/// The side a file name (no folder) says, or nothing when it says neither. Throws
/// CalibrationError naming the file when it says left or right more than once.
std::optional<SideName> sideOfFileName(const std::string& filename);

}  // namespace vtr::calibration
