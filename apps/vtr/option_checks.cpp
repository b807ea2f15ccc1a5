#include "option_checks.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "vtr/runtime/route_name.hpp"

namespace vtr::cli {
namespace {

std::string text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/// The whole text as a finite number, or NaN.
double parse(const std::string& s) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x))
    return std::nan("");
  return x;
}

}  // namespace

CLI::Validator wholeNumber(long long min) {
  return CLI::Validator(
      [min](std::string& s) -> std::string {
        const double x = parse(s);
        if (std::isnan(x) || x != std::floor(x) || x < static_cast<double>(min) || x > 1e15)
          return "must be a whole number >= " + std::to_string(min) + ", got '" + s + "'";
        return {};
      },
      "INT>=" + std::to_string(min));
}

CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const double x = parse(s);
        if (std::isnan(x) || !(x > 0.0)) return "must be a finite number > 0, got '" + s + "'";
        return {};
      },
      "NUMBER>0");
}

CLI::Validator numberIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        const double x = parse(s);
        if (std::isnan(x) || x < lo || x > hi)
          return "must be a number in [" + text(lo) + ", " + text(hi) + "], got '" + s + "'";
        return {};
      },
      "NUMBER in [" + text(lo) + ", " + text(hi) + "]");
}

CLI::Validator routeMapFile() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::filesystem::path file(s);
        if (file.extension() != ".vtrmap") file += ".vtrmap";  // "dir/name": dir/name.vtrmap
        try {
          runtime::locateRoute(file);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        s = file.string();
        return {};
      },
      "FOLDER/NAME.vtrmap");
}

}  // namespace vtr::cli
