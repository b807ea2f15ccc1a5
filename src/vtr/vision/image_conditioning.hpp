#pragma once
// Features in the dark (issue 25). A dark, noisy pair (dusk, night, a short exposure with
// the gain up) breaks detection two ways: its contrast is low, so corners of real texture fall
// under FAST's fixed thresholds, and its noise is high, so a low threshold finds corners on the
// noise, whose stereo matches are random points and whose tracks do not last. Per pair, before
// detection, from the left image:
//
//   sigma    its noise: the median |difference of two Laplacians| (locally linear structure
//            cancels; texture and edges, its tail, do not move the median)
//   contrast its texture: the upper quartile of the grey-level deviation of the 16 x 6 grid's
//            cells (the sky and blank walls are the lower cells)
//   denoise and sigma > denoise_above_sigma: both images get a 3 x 3 Gaussian first (the
//            noise falls to 0.45 sigma; corners of 9 px patches survive it)
//   brighten and mean < dark_mean: both images are brightened by min(max_gain, dark_mean /
//            mean) (descriptors are binary comparisons: the gain does not change them)
//   FAST thresholds (the detector's and the fill's) = the configured ones times
//            min(1, max(min_scale, contrast / reference_contrast)), but at least noise_sigmas
//            times the noise left (times the gain)
//
// Recorded cameras (KITTI, EuRoC, Karlsruhe: contrast 44-61, noise 1.5-2.2 grey levels) and
// the simulator's daylight (contrast 11-18, noise 0.7-1.6) keep the configured thresholds;
// the simulator's `lowlight` (contrast 7-10, noise 2-4.3) gets them lowered to its contrast.
#include <opencv2/core.hpp>

namespace vtr::vision {

struct ConditioningConfig {
  bool enabled = true;
  double reference_contrast = 12.5;  ///< grey levels: at or above, the configured thresholds
  double min_scale = 0.5;            ///< thresholds are lowered to this share at most
  /// Off by default: on paper-route under `lowlight` the denoised, brightened pair gave the
  /// obstacle check phantom points (a stop 0.8 m before nothing); the thresholds alone do not.
  bool denoise = false;
  double denoise_above_sigma = 2.5;  ///< grey levels of noise
  bool brighten = false;             ///< off by default, as denoise
  double dark_mean = 60.0;           ///< grey level: a darker left image is brightened
  double max_gain = 2.5;
  double noise_sigmas = 2.0;  ///< FAST thresholds at least this many sigmas of the noise left
};

/// Noise standard deviation (grey levels) of an 8-bit grayscale image: Immerkaer's (1996)
/// mask, with the median of its magnitude instead of the mean (robust to texture).
double estimateNoiseSigma(const cv::Mat& gray);

/// Upper quartile of the grey-level standard deviation of a 16 x 6 grid's cells.
double estimateContrast(const cv::Mat& gray);

/// What conditioning did to a pair, and the thresholds detection uses on it.
struct Conditioned {
  cv::Mat left, right;       ///< the images to detect and match on (the inputs if untouched)
  double noise_sigma = 0.0;  ///< of the left input
  double contrast = 0.0;     ///< of the left input (estimateContrast)
  double gain = 1.0;
  bool denoised = false;
  int fast_threshold = 0;
  int fill_threshold = 0;
};

/// base_fast, base_fill: the configured thresholds (orb.fast_threshold, grid.fill_threshold).
Conditioned conditionPair(const cv::Mat& left, const cv::Mat& right, int base_fast, int base_fill,
                          const ConditioningConfig& config);

}  // namespace vtr::vision
