#pragma once
// KITTI raw "synced + rectified" recordings (Geiger et al., IJRR 2013):
// image_00/ and image_01/ (gray left/right, data/%010d.png, timestamps.txt),
// oxts/ GPS/IMU, calibration text beside or above the _sync folder.
//
// Rig: P_rect_00 / P_rect_01 of calib_cam_to_cam.txt (baseline = -P01[0,3]/fx).
// Ground truth: IMU poses T_w_imu from oxts (devkit Mercator formula, first
// pose = identity; kept as fixes, TruthFrame::kGeodetic, so another recording's truth can
// use this one's origin) or gt_poses_imu_from_oxts_kitti_format.txt (TruthFrame::kOwnStart),
// carried to the rectified left camera by T_cam0_imu = R_rect_00 * T_cam0_velo * T_velo_imu:
// T_w_c = T_w_imu * T_imu_cam0. The IMU frame is x forward, y left, z up, so
// the mount is T_v_c = T_imu_cam0.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {

/// The _sync folder when `dir` is a KITTI raw recording (outer or _sync folder).
std::optional<std::filesystem::path> findKittiSyncFolder(const std::filesystem::path& dir);

/// Opens a KITTI raw recording; throws DatasetError.
std::unique_ptr<StereoDataset> openKittiRaw(const std::filesystem::path& dir);

/// One oxts record (lat lon alt roll pitch yaw, the first six numbers of its line).
using OxtsPacket = GeodeticPose;
/// Poses T_w_imu with the first pose the identity (KITTI devkit convertOxtsToPose).
std::vector<geometry::Transform> oxtsToPoses(const std::vector<OxtsPacket>& packets);
/// T_w_imu of `packet` in the frame w of `origin` (the devkit formula: Mercator scaled by
/// cos(origin.lat), R = Rz(yaw) Ry(pitch) Rx(roll), w = the origin's pose), so that the
/// packets of two recordings can share one origin.
geometry::Transform oxtsPose(const OxtsPacket& packet, const OxtsPacket& origin);

/// Parses KITTI timestamps "YYYY-MM-DD hh:mm:ss.fffffffff" to seconds since the epoch; throws
/// DatasetError naming `where` for a malformed one or an impossible date or time.
double parseKittiTimestamp(const std::string& text, const std::string& where);

}  // namespace vtr::io
