// Fuzz target: the reader of our own recording layout (io/vtr_dataset.hpp) on a small
// recording whose files are valid but for the one the input replaces (recording.hpp):
// rig.yaml, times.txt and the ground truth of the camera, or of the vehicle through the
// mount T_v_c of rig.yaml. A refusal is a DatasetError naming a file or folder of the
// recording.
#include "vtr/io/vtr_dataset.hpp"

#include "fuzz_support.hpp"
#include "recording.hpp"

namespace {

constexpr const char* kRig =
    "vtr_stereo_rig: 1\n"
    "image: {width: 640, height: 480}\n"
    "intrinsics: {fx: 400, fy: 400, cx: 320, cy: 240}\n"
    "baseline: 0.24\n";
constexpr const char* kRigWithMount =
    "vtr_stereo_rig: 1\n"
    "image: {width: 640, height: 480}\n"
    "intrinsics: {fx: 400, fy: 400, cx: 320, cy: 240}\n"
    "baseline: 0.24\n"
    "T_v_c: [0, 0, 1, 0.5, -1, 0, 0, 0, 0, -1, 0, 1.2, 0, 0, 0, 1]\n";
constexpr const char* kTimes = "0\n0.10000000000000001\n0.20000000000000001\n";
constexpr const char* kTruth =
    "0 0 0 0 0 0 0 1\n"
    "0.10000000000000001 0 0 0.30000000000000004 0 0 0 1\n"
    "0.20000000000000001 0.01 0 0.60000000000000009 0 0.0099998333 0 0.99995\n";

/// "vtr" with the camera's ground truth, "vtr-vehicle" with the vehicle's.
vtr::fuzz::Recordings& recordings() {
  static vtr::fuzz::Recordings r({"vtr/left", "vtr/right", "vtr-vehicle/left", "vtr-vehicle/right"},
                                 {{"vtr/rig.yaml", kRig},
                                  {"vtr/times.txt", kTimes},
                                  {"vtr/groundtruth_camera.tum", kTruth},
                                  {"vtr-vehicle/rig.yaml", kRigWithMount},
                                  {"vtr-vehicle/groundtruth_vehicle.tum", kTruth}},
                                 {{"vtr-vehicle/times.txt", kTimes}});
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vtr::fuzz::writeSeedsIfAsked(recordings());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vtr::fuzz::fuzzRecording(recordings(), data, size, "vtr", "vtr-vehicle",
                                  [](const auto& root) { return vtr::io::openVtrDataset(root); });
}
