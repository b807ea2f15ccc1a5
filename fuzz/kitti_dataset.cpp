// Fuzz target: the KITTI raw reader (io/kitti_raw_dataset.hpp) on a small recording whose
// files are valid but for the one the input replaces (recording.hpp): the calibration files,
// both cameras' timestamps.txt, oxts records and the pose file of a recording without oxts.
// A refusal is a DatasetError naming a file or folder of the recording.
#include "fuzz_support.hpp"
#include "recording.hpp"
#include "vtr/io/kitti_raw_dataset.hpp"

namespace {

using vtr::fuzz::RecordingFile;

constexpr const char* kCamToCam =
    "calib_time: 09-Jan-2012 13:57:47\n"
    "corner_dist: 9.950000e-02\n"
    "S_rect_00: 1.242000e+03 3.750000e+02\n"
    "R_rect_00: 9.999239e-01 9.837760e-03 -7.445048e-03 -9.869795e-03 9.999421e-01 "
    "-4.278459e-03 7.402527e-03 4.351614e-03 9.999631e-01\n"
    "P_rect_00: 7.215377e+02 0.000000e+00 6.095593e+02 0.000000e+00 0.000000e+00 7.215377e+02 "
    "1.728540e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00\n"
    "P_rect_01: 7.215377e+02 0.000000e+00 6.095593e+02 -3.875744e+02 0.000000e+00 7.215377e+02 "
    "1.728540e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00\n";
constexpr const char* kVeloToCam =
    "calib_time: 15-Mar-2012 11:37:16\n"
    "R: 7.533745e-03 -9.999714e-01 -6.166020e-04 1.480249e-02 7.280733e-04 -9.998902e-01 "
    "9.998621e-01 7.523790e-03 1.480755e-02\n"
    "T: -4.069766e-03 -7.631618e-02 -2.717806e-01\n";
constexpr const char* kImuToVelo =
    "calib_time: 25-May-2012 16:47:16\n"
    "R: 9.999976e-01 7.553071e-04 -2.035826e-03 -7.854027e-04 9.998898e-01 -1.482298e-02 "
    "2.024406e-03 1.482454e-02 9.998881e-01\n"
    "T: -8.086759e-01 3.195559e-01 -7.997231e-01\n";
constexpr const char* kTimestamps =
    "2011-09-26 13:02:25.967790592\n2011-09-26 13:02:26.070920448\n";
constexpr const char* kOxts0 =
    "49.015003823272 8.4342971002335 116.43032836914 0.035752 0.00903 -2.6087069803847 "
    "-6.811441479104 -11.275641809511 13.172716663769 -0.12475264293164 4 11 6 6 6\n";
constexpr const char* kOxts1 =
    "49.015015869445 8.4342928743331 116.42999267578 0.035667 0.00865 -2.6079416744281 "
    "-6.8011427467213 -11.287604416617 13.176216221484 -0.12575264293164 4 11 6 6 6\n";
constexpr const char* kPoses =
    "1.000000000e+00 5.746271514e-18 1.734723476e-18 0.000000000e+00 5.746271514e-18 "
    "1.000000000e+00 0.000000000e+00 0.000000000e+00 1.734723476e-18 0.000000000e+00 "
    "1.000000000e+00 0.000000000e+00\n"
    "9.999968386e-01 2.259166670e-03 -1.104089621e-03 1.442481683e+00 -2.259961665e-03 "
    "9.999971876e-01 -7.193299209e-04 1.243986096e-02 1.102461430e-03 7.218228470e-04 "
    "9.999991318e-01 1.453617253e-02\n";

/// "kitti" with oxts records, "kitti-poses" with the pose file instead.
vtr::fuzz::Recordings& recordings() {
  static vtr::fuzz::Recordings r(
      {"kitti/drive_sync/image_00/data", "kitti/drive_sync/image_01/data",
       "kitti/drive_sync/oxts/data", "kitti-poses/drive_sync/image_00/data",
       "kitti-poses/drive_sync/image_01/data"},
      {{"kitti/calib_cam_to_cam.txt", kCamToCam},
       {"kitti/calib_velo_to_cam.txt", kVeloToCam},
       {"kitti/calib_imu_to_velo.txt", kImuToVelo},
       {"kitti/drive_sync/image_00/timestamps.txt", kTimestamps},
       {"kitti/drive_sync/image_01/timestamps.txt", kTimestamps},
       {"kitti/drive_sync/oxts/data/0000000000.txt", kOxts0},
       {"kitti/drive_sync/oxts/data/0000000001.txt", kOxts1},
       {"kitti-poses/gt_poses_imu_from_oxts_kitti_format.txt", kPoses}},
      {{"kitti-poses/calib_cam_to_cam.txt", kCamToCam},
       {"kitti-poses/calib_velo_to_cam.txt", kVeloToCam},
       {"kitti-poses/calib_imu_to_velo.txt", kImuToVelo},
       {"kitti-poses/drive_sync/image_00/timestamps.txt", kTimestamps},
       {"kitti-poses/drive_sync/image_01/timestamps.txt", kTimestamps}});
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vtr::fuzz::writeSeedsIfAsked(recordings());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vtr::fuzz::fuzzRecording(recordings(), data, size, "kitti", "kitti-poses",
                                  [](const auto& root) { return vtr::io::openKittiRaw(root); });
}
