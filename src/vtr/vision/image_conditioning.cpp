#include "vtr/vision/image_conditioning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace vtr::vision {

double estimateNoiseSigma(const cv::Mat& gray) {
  if (gray.rows < 3 || gray.cols < 3) return 0.0;
  // The difference of two Laplacians cancels on locally linear image structure; on white
  // noise of sigma it has a standard deviation of 6 sigma (the kernel's squares sum to 36).
  // The median of its magnitude, not the mean (Immerkaer's), so that texture and edges,
  // which give its heavy tail, do not read as noise: median |N(0, s)| = 0.6745 s.
  const cv::Mat kernel = (cv::Mat_<float>(3, 3) << 1, -2, 1, -2, 4, -2, 1, -2, 1);
  cv::Mat response;
  cv::filter2D(gray, response, CV_16S, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  constexpr int kMax = 4 * 255 * 4;  // |response| <= 16 * 255
  std::vector<int> histogram(kMax + 1, 0);
  for (int y = 1; y < gray.rows - 1; ++y) {
    const std::int16_t* row = response.ptr<std::int16_t>(y);
    for (int x = 1; x < gray.cols - 1; ++x) ++histogram[std::min(kMax, std::abs(int(row[x])))];
  }
  const long half = long(gray.rows - 2) * long(gray.cols - 2) / 2;
  long seen = 0;
  int bin = 0;
  while (bin < kMax && seen + histogram[bin] <= half) seen += histogram[bin++];
  // Within the bin, linearly: the responses are integers, the noise is not.
  const double median = bin + (histogram[bin] > 0 ? double(half - seen) / histogram[bin] : 0.0);
  return median / (0.6745 * 6.0);
}

double estimateContrast(const cv::Mat& gray) {
  constexpr int kCols = 16, kRows = 6;
  if (gray.cols < kCols || gray.rows < kRows) return 0.0;
  std::vector<double> deviation;
  deviation.reserve(kCols * kRows);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      const cv::Rect cell(c * gray.cols / kCols, r * gray.rows / kRows, gray.cols / kCols,
                          gray.rows / kRows);
      cv::Scalar mean, sd;
      cv::meanStdDev(gray(cell), mean, sd);
      deviation.push_back(sd[0]);
    }
  auto q = deviation.begin() + deviation.size() * 3 / 4;
  std::nth_element(deviation.begin(), q, deviation.end());
  return *q;
}

Conditioned conditionPair(const cv::Mat& left, const cv::Mat& right, int base_fast, int base_fill,
                          const ConditioningConfig& config) {
  Conditioned out;
  out.left = left;
  out.right = right;
  out.fast_threshold = base_fast;
  out.fill_threshold = base_fill;
  if (!config.enabled) return out;
  out.noise_sigma = estimateNoiseSigma(left);
  out.contrast = estimateContrast(left);
  double sigma = out.noise_sigma;
  if (config.denoise && sigma > config.denoise_above_sigma) {
    cv::GaussianBlur(left, out.left, cv::Size(3, 3), 0.0);
    cv::GaussianBlur(right, out.right, cv::Size(3, 3), 0.0);
    out.denoised = true;
    sigma *= 0.45;  // the 3 x 3 Gaussian's (1 2 1)^2 / 16 on white noise: sqrt(0.1914)
  }
  const double mean = cv::mean(out.left)[0];
  if (config.brighten && mean > 0.0 && mean < config.dark_mean) {
    out.gain = std::min(config.max_gain, config.dark_mean / mean);
    cv::Mat l, r;
    out.left.convertTo(l, CV_8U, out.gain);
    out.right.convertTo(r, CV_8U, out.gain);
    out.left = l;
    out.right = r;
    sigma *= out.gain;
  }
  const double scale = config.reference_contrast > 0.0
                           ? std::clamp(out.contrast / config.reference_contrast,
                                        std::min(config.min_scale, 1.0), 1.0)
                           : 1.0;
  const int floor = static_cast<int>(std::lround(config.noise_sigmas * sigma));
  out.fast_threshold = std::max(static_cast<int>(std::lround(base_fast * scale)), floor);
  out.fill_threshold = std::max(static_cast<int>(std::lround(base_fill * scale)), floor);
  return out;
}

}  // namespace vtr::vision
