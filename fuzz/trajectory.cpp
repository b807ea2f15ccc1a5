// Fuzz target: the trajectory readers (io/trajectory_io.hpp), KITTI and TUM, and the format
// detection. The input is the file. A pose read back is written and read again: the round
// trip must give the same poses.
#include <cmath>

#include "fuzz_support.hpp"
#include "vtr/io/trajectory_io.hpp"

namespace {

using vtr::io::StampedPose;
using vtr::io::TrajectoryFormat;

void checkRoundTrip(const std::vector<StampedPose>& poses, TrajectoryFormat format) {
  const auto file = vtr::fuzz::scratchDir() / "written.txt";
  vtr::io::writeTrajectory(file, poses, format);
  const std::vector<StampedPose> back = vtr::io::readTrajectory(file, format);
  if (back.size() != poses.size()) vtr::fuzz::finding("round trip changed the pose count");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double scale = std::max(1.0, poses[i].T.matrix().cwiseAbs().maxCoeff());
    if (!poses[i].T.isApprox(back[i].T, 1e-9) &&
        (poses[i].T.matrix() - back[i].T.matrix()).cwiseAbs().maxCoeff() > 1e-9 * scale)
      vtr::fuzz::finding("round trip changed pose " + std::to_string(i));
    if (poses[i].t != back[i].t) vtr::fuzz::finding("round trip changed a time");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = vtr::fuzz::writeScratchFile("trajectory.txt", data, size);
  for (const TrajectoryFormat format : {TrajectoryFormat::kKitti, TrajectoryFormat::kTum}) {
    std::vector<StampedPose> poses;
    if (vtr::fuzz::readsOrRefuses<std::runtime_error>(
            [&] { poses = vtr::io::readTrajectory(file, format); }, file.string()))
      checkRoundTrip(poses, format);
  }
  vtr::fuzz::readsOrRefuses<std::runtime_error>([&] { vtr::io::detectTrajectoryFormat(file); },
                                                file.string());
  return 0;
}
