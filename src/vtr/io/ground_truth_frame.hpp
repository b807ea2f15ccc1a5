#pragma once
// Ground truths of two recordings in one frame. Each reader gives a recording's camera poses
// T_w_c in its own world frame w (stereo_dataset.hpp, TruthFrame): a KITTI recording's w is
// the pose of its own first oxts fix, so the truths of two drives of a route are w1 and w2
// apart, and comparing them directly measures that offset, not a localization. inFrameOf()
// puts one recording's truth in the other's w:
//
//   geodetic (oxts)   T_w1_c = T_w1_imu(fix; Mercator origin and scale of recording 1) T_imu_c
//   shared (Vicon room, simulator world, ENU)   as it is
//   own start (a pose file starting at the identity)   cannot be related: no result
#include <optional>
#include <string>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {

/// `truth` in the world frame of `reference`, or nothing, with the reason in *why, when the
/// two cannot be put in one frame.
std::optional<GroundTruth> inFrameOf(const GroundTruth& truth, const GroundTruth& reference,
                                     std::string* why);

}  // namespace vtr::io
