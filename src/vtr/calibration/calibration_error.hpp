#pragma once
// The error every calibration step throws for bad input (missing or unreadable
// images, no board found, too few or degenerate views, nonsense board sizes):
// the message names the file or the views and says what to do.
#include <stdexcept>

namespace vtr::calibration {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtr::calibration
