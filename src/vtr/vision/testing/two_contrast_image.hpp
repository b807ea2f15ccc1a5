#pragma once
// A test image of two textures: blurred noise at full contrast in the left half and at
// a quarter of it in the right half, so a detector capped at its strongest candidates
// takes the left half only.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vtr::vision::testing {

inline cv::Mat twoContrastImage(int width = 640, int height = 480, unsigned seed = 5) {
  cv::Mat noise(height, width, CV_8U);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::Mat image(height, width, CV_8U);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double centred = (noise.at<std::uint8_t>(v, u) - 128.0) * 4.0;
      const double gain = u < width / 2 ? 1.0 : 0.25;
      image.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(128.0 + gain * centred);
    }
  return image;
}

}  // namespace vtr::vision::testing
