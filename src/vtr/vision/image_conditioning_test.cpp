// Features in the dark: the noise estimate, what conditioning does to a daylight and to a
// dark noisy pair, and that on the dark pair the corners it finds are the texture's (found
// again under other noise), not the noise's.
#include "vtr/vision/image_conditioning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::vision {
namespace {

/// Smooth texture (blobs of a few px) of contrast `contrast` around `mean`, `width` + 40 px wide.
cv::Mat texture(double mean, double contrast, unsigned seed) {
  cv::Mat noise(480, 680, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::Scalar m, sd;
  cv::meanStdDev(noise, m, sd);
  cv::Mat out;
  noise.convertTo(out, CV_8U, contrast / sd[0], mean);
  return out;
}

cv::Mat withNoise(const cv::Mat& image, double sigma, unsigned seed) {
  cv::Mat n(image.size(), CV_32F);
  cv::RNG rng(seed);
  rng.fill(n, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat f;
  image.convertTo(f, CV_32F);
  cv::Mat out;
  cv::Mat(f + n).convertTo(out, CV_8U);
  return out;
}

struct Pair {
  cv::Mat left, right;
};

/// A fronto-parallel textured plane at 12 px disparity.
Pair plane(double mean, double contrast, double noise) {
  const cv::Mat t = texture(mean, contrast, 7);
  return {withNoise(t(cv::Rect(20, 0, 640, 480)), noise, 1),
          withNoise(t(cv::Rect(32, 0, 640, 480)), noise, 2)};
}

TEST(ImageConditioning, TheNoiseEstimateReadsTheNoiseNotTheTexture) {
  const cv::Mat flat(480, 640, CV_8U, cv::Scalar(100));
  EXPECT_NEAR(estimateNoiseSigma(withNoise(flat, 4.0, 3)), 4.0, 0.3);
  EXPECT_NEAR(estimateNoiseSigma(withNoise(flat, 1.0, 3)), 1.0, 0.2);
  const cv::Mat smooth = texture(120, 30, 5)(cv::Rect(0, 0, 640, 480));
  EXPECT_LT(estimateNoiseSigma(smooth), 1.5);  // blobs of 2 px sigma, contrast 30
}

TEST(ImageConditioning, DaylightIsLeftAloneADarkPairIsDenoisedBrightenedAndItsThresholdsFollowIt) {
  ConditioningConfig c;
  c.denoise = c.brighten = true;
  const Pair day = plane(120, 30, 1.0);
  const Conditioned d = conditionPair(day.left, day.right, 15, 7, c);
  EXPECT_FALSE(d.denoised);
  EXPECT_DOUBLE_EQ(d.gain, 1.0);
  EXPECT_EQ(d.fast_threshold, 15);
  EXPECT_EQ(d.fill_threshold, 7);
  EXPECT_EQ(d.left.data, day.left.data);  // untouched: no copy
  const Pair dark = plane(40, 15, 4.0);
  const Conditioned n = conditionPair(dark.left, dark.right, 15, 7, c);
  EXPECT_TRUE(n.denoised);
  EXPECT_NEAR(n.noise_sigma, 4.0, 0.6);
  EXPECT_NEAR(n.gain, 60.0 / 40.0, 0.05);
  EXPECT_NEAR(cv::mean(n.left)[0], 60.0, 1.5);
  // Its texture's contrast keeps the thresholds; the noise left, 2 x 4 x 0.45 x 1.5 = 5.4,
  // does not raise them either.
  EXPECT_EQ(n.fill_threshold, 7);
  EXPECT_EQ(n.fast_threshold, 15);
  // Weak texture in the dark with little noise: the thresholds follow its contrast (about 6
  // against the reference 12.5: half) down to the noise floor.
  const Pair weak = plane(40, 6, 1.0);
  const Conditioned w = conditionPair(weak.left, weak.right, 15, 7, c);
  EXPECT_NEAR(w.contrast, 6.0, 0.8);
  EXPECT_GE(w.fast_threshold, 8);
  EXPECT_LE(w.fast_threshold, 10);
  EXPECT_GE(w.fill_threshold, 4);
  EXPECT_LE(w.fill_threshold, 5);
  ConditioningConfig off;
  off.enabled = false;
  EXPECT_FALSE(conditionPair(dark.left, dark.right, 15, 7, off).denoised);
}

/// Share of a's features with one of b's within 1.5 px (the same texture, other noise).
double repeatable(const StereoFrame& a, const StereoFrame& b) {
  int found = 0;
  for (const StereoFeature& fa : a.features)
    for (const StereoFeature& fb : b.features)
      if (std::hypot(fa.obs.u - fb.obs.u, fa.obs.v - fb.obs.v) <= 1.5) {
        ++found;
        break;
      }
  return a.features.empty() ? 0.0 : double(found) / double(a.features.size());
}

TEST(ImageConditioning, OnADarkNoisyPairTheSameCornersAreFoundAgainUnderOtherNoise) {
  const camera::StereoRig rig{500.0, 500.0, 320.0, 240.0, 0.24, 640, 480};
  const cv::Mat t = texture(40, 10, 7);  // dark, weak texture
  auto pair = [&](unsigned seed) {
    return Pair{withNoise(t(cv::Rect(20, 0, 640, 480)), 4.0, seed),
                withNoise(t(cv::Rect(32, 0, 640, 480)), 4.0, seed + 1)};
  };
  const Pair a = pair(1), b = pair(3);
  StereoExtractorConfig on;
  on.conditioning.denoise = on.conditioning.brighten = true;
  StereoExtractorConfig off;
  off.conditioning.enabled = false;
  StereoExtractor with(rig, on), without(rig, off);
  const double r_with =
      repeatable(with.extract(a.left, a.right, 0.0), with.extract(b.left, b.right, 0.1));
  const double r_without =
      repeatable(without.extract(a.left, a.right, 0.0), without.extract(b.left, b.right, 0.1));
  std::printf(
      "dark pair, features found again under other noise: %.0f %% with conditioning, "
      "%.0f %% without\n",
      100.0 * r_with, 100.0 * r_without);
  EXPECT_GT(r_with, r_without + 0.03);  // 73 % against 67 % measured
}

}  // namespace
}  // namespace vtr::vision
