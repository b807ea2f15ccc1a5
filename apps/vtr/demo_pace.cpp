#include "demo_pace.hpp"

namespace vtr::cli {

DemoPace demoPace(double rate, double speed, bool long_run) {
  DemoPace pace;
  pace.rate = rate > 0 ? rate : (long_run ? 5.0 : 10.0);
  if (speed > 0)
    pace.speed = speed;
  else if (long_run)
    pace.speed = 1.0;
  return pace;
}

runtime::Config pacedConfig(runtime::Config config, const DemoPace& pace) {
  if (pace.speed) config.repeat.tracker.nominal_speed = *pace.speed;
  return config;
}

}  // namespace vtr::cli
