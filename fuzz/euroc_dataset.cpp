// Fuzz target: the EuRoC/ASL reader (io/euroc_dataset.hpp, io/euroc_calibration.hpp) on a
// small recording whose files are valid but for the one the input replaces (recording.hpp):
// both cameras' sensor.yaml (readAslCamera, then the stereo rectification) and data.csv, and
// the ground truth as data.csv or as a *_tum.txt file. The cameras are EuRoC's cam0 and cam1
// scaled to 64 x 40 pixels so that the rectification maps are quick to make. A refusal is a
// DatasetError naming a file or folder of the recording.
#include "vtr/io/euroc_dataset.hpp"

#include "fuzz_support.hpp"
#include "recording.hpp"
#include "vtr/io/euroc_calibration.hpp"

namespace {

constexpr const char* kCam0 =
    "%YAML:1.0\n"
    "sensor_type: camera\n"
    "T_BS:\n"
    "  cols: 4\n"
    "  rows: 4\n"
    "  data: [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,\n"
    "         0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,\n"
    "        -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,\n"
    "         0.0, 0.0, 0.0, 1.0]\n"
    "rate_hz: 20\n"
    "resolution: [64, 40]\n"
    "camera_model: pinhole\n"
    "intrinsics: [39.03, 38.92, 31.25, 21.14] #fu, fv, cu, cv\n"
    "distortion_model: radial-tangential\n"
    "distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n";
constexpr const char* kCam1 =
    "%YAML:1.0\n"
    "sensor_type: camera\n"
    "T_BS:\n"
    "  cols: 4\n"
    "  rows: 4\n"
    "  data: [0.0125552670891, -0.999755099723, 0.0182237714554, -0.0198435579556,\n"
    "         0.999598781151, 0.0130119051815, 0.0251588363115, 0.0453689425024,\n"
    "        -0.0253898008918, 0.0179005838253, 0.999517347078, 0.00786212447038,\n"
    "         0.0, 0.0, 0.0, 1.0]\n"
    "rate_hz: 20\n"
    "resolution: [64, 40]\n"
    "camera_model: pinhole\n"
    "intrinsics: [38.94, 38.82, 32.34, 21.72] #fu, fv, cu, cv\n"
    "distortion_model: radial-tangential\n"
    "distortion_coefficients: [-0.28368365,  0.07451284, -0.00010473, -3.55590700e-05]\n";
constexpr const char* kImages =
    "#timestamp [ns],filename\n"
    "1403715273262142976,1403715273262142976.png\n"
    "1403715273312143104,1403715273312143104.png\n";
constexpr const char* kTruthCsv =
    "#time(ns),px,py,pz,qw,qx,qy,qz,vx,vy,vz,bwx,bwy,bwz,bax,bay,baz\n"
    "1403715273262142976,0.878895,2.1834,0.948427,0.069433,-0.824237,-0.106942,-0.551702,"
    "0.00157587,0.00179383,-0.00231615,-0.00224703,0.0215352,0.0770299,-0.0180115,0.0659796,"
    "0.0309774\n"
    "1403715273312143104,0.878973,2.18348,0.948329,0.0694375,-0.824253,-0.106951,-0.551676,"
    "0.00176904,0.00157506,-0.00147218,-0.00224702,0.0215352,0.0770299,-0.0180079,0.0659832,"
    "0.0309754\n";
constexpr const char* kTruthTum =
    "# timestamp(s) tx ty tz qx qy qz qw\n"
    "1403715273.26214 0.878612 2.142470 0.947262 -0.828459 -0.058956 -0.553641 0.060514\n"
    "1403715273.31214 0.878658 2.142398 0.947252 -0.828433 -0.059051 -0.553664 0.060571\n";

/// "euroc" with data.csv ground truth, "euroc-tum" with a *_tum.txt file.
vtr::fuzz::Recordings& recordings() {
  static vtr::fuzz::Recordings r(
      {"euroc/mav0/cam0/data", "euroc/mav0/cam1/data", "euroc-tum/mav0/cam0/data",
       "euroc-tum/mav0/cam1/data", "euroc/mav0/state_groundtruth_estimate0",
       "euroc-tum/mav0/state_groundtruth_estimate0"},
      {{"euroc/mav0/cam0/sensor.yaml", kCam0},
       {"euroc/mav0/cam1/sensor.yaml", kCam1},
       {"euroc/mav0/cam0/data.csv", kImages},
       {"euroc/mav0/cam1/data.csv", kImages},
       {"euroc/mav0/state_groundtruth_estimate0/data.csv", kTruthCsv},
       {"euroc-tum/mav0/state_groundtruth_estimate0/vicon_gt_tum.txt", kTruthTum}},
      {{"euroc-tum/mav0/cam0/sensor.yaml", kCam0},
       {"euroc-tum/mav0/cam1/sensor.yaml", kCam1},
       {"euroc-tum/mav0/cam0/data.csv", kImages},
       {"euroc-tum/mav0/cam1/data.csv", kImages}});
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vtr::fuzz::writeSeedsIfAsked(recordings());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vtr::fuzz::fuzzRecording(recordings(), data, size, "euroc", "euroc-tum",
                                  [](const auto& root) { return vtr::io::openEuroc(root); });
}
