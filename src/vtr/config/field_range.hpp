#pragma once
// The valid values of one numeric config key, checked on load and printed in the key's
// comment: "> 0", ">= 1", "in [0, 1]", "in (0, 1)".
#include <limits>
#include <string>

namespace vtr::config {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself is excluded
  bool hi_open = false;  ///< hi itself is excluded

  bool contains(double value) const;
  /// "> 0", "in [0, 0.9]", ... ; empty when every value is valid.
  std::string describe() const;
};

/// Every value of the type.
constexpr Range anyValue() { return {}; }
/// value > 0
constexpr Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
/// value >= lo
constexpr Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
/// lo <= value <= hi
constexpr Range closed(double lo, double hi) { return {lo, hi}; }
/// lo < value <= hi
constexpr Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }
/// lo < value < hi
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
/// lo <= value < hi
constexpr Range closedOpen(double lo, double hi) { return {lo, hi, false, true}; }

}  // namespace vtr::config
