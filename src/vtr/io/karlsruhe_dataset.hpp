#pragma once
// KIT Karlsruhe stereo sequences (cvlibs "Karlsruhe Dataset"): rectified gray
// images/I1_%06d.png (left) and I2_%06d.png (right), calib.txt, and rough
// GPS/INS insdata.txt ("t_ns lat lon alt x y z roll pitch yaw", x y z metric
// east/north/up).
//
// Rig: P1_roi / P2_roi (the images are cropped to the calibration roi),
// baseline = -P2_roi[0,3] / fx, size from "roi: x0 x1 y0 y1". Timestamps from
// insdata.txt, which must then have one row per frame with increasing times (else
// DatasetError naming the line); 10 Hz when there is no insdata.txt.
// Ground truth is translation only: T_w_c holds the ENU position of the INS
// with an identity rotation and translation_only = true (its roll/pitch/yaw
// columns are not usable). No camera mount is known.
#include <filesystem>
#include <memory>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {

/// True when `dir` has calib.txt and images/I1_000000.png.
bool looksLikeKarlsruhe(const std::filesystem::path& dir);

/// Opens a Karlsruhe recording; throws DatasetError.
std::unique_ptr<StereoDataset> openKarlsruhe(const std::filesystem::path& dir);

}  // namespace vtr::io
