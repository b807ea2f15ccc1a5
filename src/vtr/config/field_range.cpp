#include "vtr/config/field_range.hpp"

#include <cmath>
#include <sstream>

#include "vtr/config/scalar_text.hpp"

namespace vtr::config {
namespace {

// Integral bounds print as integers ("1", not "1.0"): a range reads as a rule, not as YAML.
std::string bound(double value) {
  if (std::isfinite(value) && value == std::round(value) && std::abs(value) < 1e15) {
    std::ostringstream out;
    out << static_cast<long long>(value);
    return out.str();
  }
  return formatDouble(value);
}

}  // namespace

bool Range::contains(double value) const {
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  return above && below;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + bound(lo) + ", " + bound(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + bound(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + bound(hi);
  return "";
}

}  // namespace vtr::config
