#pragma once
// EuRoC MAV recordings in the ASL layout (Burri et al., IJRR 2016):
// mav0/cam0 (left) and mav0/cam1 (right), each with data.csv
// ("timestamp_ns,filename"), data/ and sensor.yaml. Images are raw
// (distorted, unrectified); load() undistorts and rectifies them
// (euroc_calibration.hpp) and rig() is the rectified rig.
//
// Frames are the cam0 timestamps; each needs a cam1 entry with the same time
// (extra cam1 entries are ignored). Ground truth: body poses T_w_b from
// mav0/state_groundtruth_estimate0 (data.csv in the EuRoC format, or a
// *_tum.txt file), interpolated to image times (nullopt outside it), mapped
// to the rectified left camera: T_w_c = T_w_b * T_b_c0 * R_rect0^T.
// The mount on a vehicle is unknown (T_v_c is nullopt).
#include <filesystem>
#include <memory>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {

/// True when `dir` (or dir/mav0) has cam0/data.csv and cam1/data.csv.
bool looksLikeEuroc(const std::filesystem::path& dir);

/// Opens an EuRoC/ASL recording; throws DatasetError.
std::unique_ptr<StereoDataset> openEuroc(const std::filesystem::path& dir);

}  // namespace vtr::io
