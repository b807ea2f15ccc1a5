#include "vtr/runtime/sensor_health.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <opencv2/core.hpp>

namespace vtr::runtime {
namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty() || a.size() != b.size() || a.type() != b.type()) return false;
  if (a.data == b.data && a.step == b.step) return true;
  const std::size_t row_bytes = a.cols * a.elemSize();
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), row_bytes) != 0) return false;
  return true;
}

double meanGrey(const cv::Mat& image) { return cv::mean(image)[0]; }

FrameVerdict pairFault(FrameFault fault, bool left, bool right, double mean) {
  FrameVerdict v;
  if (!left && !right) return v;
  v.fault = fault;
  v.left = left;
  v.right = right;
  v.mean = mean;
  return v;
}

/// "images" / "left image" / "right image", or with "camera" instead.
std::string which(const FrameVerdict& v, const char* noun) {
  if (v.left && v.right) return std::string(noun) == "camera" ? "camera" : "images";
  return std::string(v.left ? "left " : "right ") + noun;
}

std::uint64_t& countOf(SensorFaultCounts& c, FrameFault f) {
  switch (f) {
    case FrameFault::kBlack:
      return c.black;
    case FrameFault::kSaturated:
      return c.saturated;
    case FrameFault::kFrozen:
      return c.frozen;
    default:
      return c.missing;
  }
}

std::uint64_t countIn(const SensorFaultCounts& c, FrameFault f) {
  return countOf(const_cast<SensorFaultCounts&>(c), f);  // reads only
}

/// "2 black, 1 frozen"
std::string kindsText(const SensorFaultCounts& c) {
  std::string text;
  const auto add = [&text](std::uint64_t n, const char* kind) {
    if (n > 0) text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
  };
  add(c.black, "black");
  add(c.saturated, "saturated");
  add(c.frozen, "frozen");
  add(c.missing, "with a camera missing");
  return text;
}

std::string plural(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::optional<std::string> validationError(const SensorFaultConfig& c) {
  if (!(c.saturated_mean > c.black_mean))
    return "saturated_mean must be > black_mean (" + format("%g", c.black_mean) + ")";
  if (!(c.max_bad_frames >= 0 && c.max_bad_stamps >= 0 && c.max_bad_s >= 0.0))
    return "max_bad_frames must be >= 0, max_bad_stamps >= 0 and max_bad_s >= 0";
  return std::nullopt;
}

FrameVerdict classifyFrame(const StereoInput& in, const StereoInput* previous,
                           const SensorFaultConfig& c) {
  if (in.pair.left.empty() || in.pair.right.empty()) {
    FrameVerdict v =
        pairFault(FrameFault::kLeftMissing, in.pair.left.empty(), in.pair.right.empty(), 0.0);
    v.fault = v.left && v.right ? FrameFault::kBothMissing
              : v.left          ? FrameFault::kLeftMissing
                                : FrameFault::kRightMissing;
    return v;
  }
  const double left = meanGrey(in.pair.left), right = meanGrey(in.pair.right);
  if (left < c.black_mean || right < c.black_mean)
    return pairFault(FrameFault::kBlack, left < c.black_mean, right < c.black_mean,
                     std::min(left, right));
  if (left > c.saturated_mean || right > c.saturated_mean)
    return pairFault(FrameFault::kSaturated, left > c.saturated_mean, right > c.saturated_mean,
                     std::max(left, right));
  if (c.detect_frozen && previous)
    return pairFault(FrameFault::kFrozen, identical(in.pair.left, previous->pair.left),
                     identical(in.pair.right, previous->pair.right), 0.0);
  return {};
}

std::string describe(const FrameVerdict& v) {
  switch (v.fault) {
    case FrameFault::kNone:
      return "no fault";
    case FrameFault::kLeftMissing:
      return "left camera missing";
    case FrameFault::kRightMissing:
      return "right camera missing";
    case FrameFault::kBothMissing:
      return "both cameras missing";
    case FrameFault::kBlack:
      return which(v, "image") + " black";
    case FrameFault::kSaturated:
      return which(v, "image") + " saturated";
    case FrameFault::kFrozen:
      return which(v, "camera") + " frozen";
  }
  return "unknown fault";
}

std::string describe(const SensorFaultCounts& c) {
  std::string text;
  if (c.skipped() > 0)
    text = plural(c.skipped(), "frame", "frames") + " skipped (" + kindsText(c) + "; at most " +
           std::to_string(c.longest_run) + " in a row)";
  if (c.stamps > 0)
    text += (text.empty() ? "" : ", ") + plural(c.stamps, "frame", "frames") +
            " refused for their timestamp";
  return text.empty() ? "none" : text;
}

void SensorHealth::reset() {
  counts_ = {};
  run_ = {};
  previous_.reset();
  last_good_stamp_.reset();
  frames_ = 0;
}

FrameDecision SensorHealth::check(const StereoInput& input) {
  ++frames_;
  FrameDecision d;
  if (!config_.enabled) return d;
  d.verdict = classifyFrame(input, previous_ ? &*previous_ : nullptr, config_);
  previous_ = StereoInput{input.pair, std::nullopt, 0.0};
  if (!d.verdict) {
    run_ = {};
    last_good_stamp_ = input.pair.stamp;
    return d;
  }
  d.use = false;
  if (run_.skipped() == 0) {
    run_first_ = frames_;
    run_first_stamp_ = input.pair.stamp;
  }
  ++countOf(run_, d.verdict.fault);
  ++countOf(counts_, d.verdict.fault);
  counts_.longest_run = std::max(counts_.longest_run, run_.skipped());
  d.stop = stopReason(d.verdict, input.pair.stamp);
  return d;
}

std::optional<std::string> SensorHealth::stopReason(const FrameVerdict& v, double stamp) const {
  const double since = stamp - last_good_stamp_.value_or(run_first_stamp_);
  const bool too_many = run_.skipped() > static_cast<std::uint64_t>(config_.max_bad_frames);
  if (!too_many && !(since > config_.max_bad_s)) return std::nullopt;
  const std::string frames = "frames " + std::to_string(run_first_) + "-" + std::to_string(frames_);
  const std::string lasted = " for " + format("%.1f s", since) + " (" + frames;
  if (countIn(run_, v.fault) != run_.skipped())
    return "sensor faults" + lasted + ": " + kindsText(run_) + ")";
  switch (v.fault) {
    case FrameFault::kFrozen:
      return describe(v) + lasted + " identical to the one before)";
    case FrameFault::kBlack:
      return describe(v) + lasted + format(", mean grey %.1f < %g)", v.mean, config_.black_mean);
    case FrameFault::kSaturated:
      return describe(v) + lasted +
             format(", mean grey %.1f > %g)", v.mean, config_.saturated_mean);
    case FrameFault::kBothMissing:
      return describe(v) + lasted + " without images)";
    default:
      return describe(v) + lasted + " without a " + (v.left ? "left" : "right") + " image)";
  }
}

std::optional<std::string> StampCheck::refused(double stamp, double last) {
  ++refused_;
  ++run_;
  if (run_ != static_cast<std::uint64_t>(max_) + 1) return std::nullopt;
  return "timestamps out of order: " + std::to_string(run_) + " frames in a row refused (" +
         (std::isfinite(stamp) ? format("stamp %.3f s not after %.3f s", stamp, last)
                               : std::string("stamp not finite")) +
         ")";
}

}  // namespace vtr::runtime
