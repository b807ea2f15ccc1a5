#include "vtr/vision/stereo_extractor.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vtr/vision/cell_fill.hpp"

namespace vtr::vision {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void checkImage(const cv::Mat& image, const char* which, const camera::StereoRig& rig) {
  std::ostringstream os;
  if (image.empty()) {
    os << which << " image is empty";
  } else if (image.type() != CV_8UC1) {
    os << which << " image must be 8-bit grayscale (CV_8UC1), got type " << image.type();
  } else if (image.cols != rig.width || image.rows != rig.height) {
    os << which << " image is " << image.cols << "x" << image.rows << " but the calibration says "
       << rig.width << "x" << rig.height;
  } else {
    return;
  }
  throw std::invalid_argument(os.str());
}

}  // namespace

StereoExtractor::StereoExtractor(const camera::StereoRig& rig, const StereoExtractorConfig& config)
    : rig_(rig),
      config_(config),
      detector_(makeOrbDetector(config.orb, config.feature_type)),
      matcher_(config.stereo),
      patch_matcher_(config.patch) {
  camera::validateOrThrow(rig, "stereo extractor");
}

StereoFrame StereoExtractor::extract(const cv::Mat& left_in, const cv::Mat& right_in,
                                     double timestamp, ExtractionTimes* times) {
  checkImage(left_in, "left", rig_);
  checkImage(right_in, "right", rig_);
  const auto t0 = Clock::now();
  const Conditioned pair = conditionPair(left_in, right_in, config_.orb.fast_threshold,
                                         config_.grid.fill_threshold, config_.conditioning);
  const cv::Mat& left = pair.left;
  const cv::Mat& right = pair.right;
  detector_->setFastThreshold(pair.fast_threshold);
  GridConfig grid = config_.grid;
  grid.fill_threshold = pair.fill_threshold;
  // Detect many candidates, spread them over the grid, then describe only those kept:
  // a view dominated by strong texture (gravel) no longer crowds weak but stable texture
  // (walls, far terrain) out of the candidates, and descriptors cost only what is kept.
  const std::vector<cv::KeyPoint> left_all = detector_->detect(left);
  std::vector<cv::KeyPoint> right_kps;
  cv::Mat right_desc;
  if (config_.method == StereoMethod::kDescriptor)
    detector_->detectAndDescribe(right, right_kps, right_desc);
  const std::vector<int> kept = bucketKeypoints(left_all, rig_.width, rig_.height, grid);
  std::vector<cv::KeyPoint> left_kps;
  left_kps.reserve(kept.size());
  for (int i : kept) left_kps.push_back(left_all[static_cast<std::size_t>(i)]);
  const CellFillOptions fill{.border = config_.orb.edge_threshold,
                             .size = static_cast<float>(config_.orb.patch_size),
                             .oriented = detector_->type() == FeatureType::kOrb};
  for (const cv::KeyPoint& k : fillSparseCells(left, left_kps, grid, fill)) left_kps.push_back(k);
  // describe() may reorder the keypoints (ORB groups them by level).
  const cv::Mat left_desc = detector_->describe(left, left_kps);
  const auto t1 = Clock::now();

  const std::vector<StereoMatch> matches =
      config_.method == StereoMethod::kPatch
          ? matchPatches(left_kps, left, right)
          : matcher_.match(left_kps, left_desc, right_kps, right_desc, left, right,
                           detector_->scaleFactor());
  StereoFrame frame;
  frame.timestamp = timestamp;
  frame.feature_type = detector_->type();
  // The frame outlives the pair (VO keeps its keyframe's image): a borrowed buffer (not
  // reference counted, e.g. a ROS message's pixels wrapped without a copy) is copied.
  frame.left_image = left.u != nullptr || left.empty() ? left : left.clone();
  frame.features.reserve(matches.size());
  frame.descriptors.create(static_cast<int>(matches.size()), left_desc.cols, left_desc.type());
  for (std::size_t i = 0; i < matches.size(); ++i) {
    const StereoMatch& m = matches[i];
    StereoFeature f;
    f.obs = {m.u, m.v, m.disparity};
    f.p_c = camera::triangulate(rig_, f.obs);
    f.cov_c = camera::triangulationCovariance(rig_, f.obs, config_.pixel_sigma);
    f.response = left_kps[m.left].response;
    f.octave = static_cast<std::uint8_t>(left_kps[m.left].octave);
    f.fill = left_kps[m.left].class_id == kFillClassId;
    frame.features.push_back(f);
    left_desc.row(m.left).copyTo(frame.descriptors.row(static_cast<int>(i)));
  }
  if (times) {
    times->detect_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    times->stereo_ms = msSince(t1);
    times->noise_sigma = pair.noise_sigma;
    times->gain = pair.gain;
    times->denoised = pair.denoised;
  }
  return frame;
}

std::vector<StereoMatch> StereoExtractor::matchPatches(const std::vector<cv::KeyPoint>& kps,
                                                       const cv::Mat& left,
                                                       const cv::Mat& right) const {
  std::vector<StereoMatch> matches;
  matches.reserve(kps.size());
  for (std::size_t i = 0; i < kps.size(); ++i) {
    const int u = static_cast<int>(std::lround(kps[i].pt.x));
    const int v = static_cast<int>(std::lround(kps[i].pt.y));
    if (const auto m = patch_matcher_.match(left, right, u, v))
      matches.push_back({static_cast<int>(i), -1, float(u), float(v), m->disparity});
  }
  return matches;
}

}  // namespace vtr::vision
