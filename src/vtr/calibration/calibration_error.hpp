#pragma once
// The error every calibration step throws for bad input (missing or unreadable
// images, no board found, too few or degenerate views, nonsense board sizes):
// the message names the file or the views and says what to do.
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace vtr::calibration {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "WHAT: OpenCV failed in FUNC: MESSAGE" for an exception OpenCV threw while working on WHAT
/// (a file, a folder): OpenCV's own text names its source file, not the user's.
inline CalibrationError openCvError(const std::string& what, const cv::Exception& e) {
  return CalibrationError(what + ": OpenCV failed" + (e.func.empty() ? "" : " in " + e.func) +
                          ": " + e.err);
}

/// Runs f(); a cv::Exception becomes openCvError(what, ...).
template <typename F>
auto orCalibrationError(const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const cv::Exception& e) {
    throw openCvError(what, e);
  }
}

}  // namespace vtr::calibration
