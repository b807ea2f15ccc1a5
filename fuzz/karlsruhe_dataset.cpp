// Fuzz target: the Karlsruhe reader (io/karlsruhe_dataset.hpp) on a small recording whose
// files are valid but for the one the input replaces (recording.hpp): calib.txt (with a roi
// or, without one, the image size of the first left image) and insdata.txt. The recording
// has three frames of 8 x 6 pixels. A refusal is a DatasetError naming a file or folder of the
// recording.
#include "vtr/io/karlsruhe_dataset.hpp"

#include <opencv2/imgcodecs.hpp>

#include "fuzz_support.hpp"
#include "recording.hpp"

namespace {

constexpr const char* kCalib =
    "calib_time: 09-Mar-2010 16:52:08\n"
    "corner_dist: 1.000000e-01\n"
    "roi: 2.600000e+01 1.369000e+03 7.000000e+01 4.410000e+02\n"
    "P1_roi: 6.452401e+02 0.000000e+00 6.359587e+02 0.000000e+00 0.000000e+00 6.452401e+02 "
    "1.941291e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00\n"
    "P2_roi: 6.452401e+02 0.000000e+00 6.359587e+02 -3.682632e+02 0.000000e+00 6.452401e+02 "
    "1.941291e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00\n";
constexpr const char* kCalibWithoutRoi =
    "P1_roi: 6.0 0.0 4.0 0.0 0.0 6.0 3.0 0.0 0.0 0.0 1.0 0.0\n"
    "P2_roi: 6.0 0.0 4.0 -3.0 0.0 6.0 3.0 0.0 0.0 0.0 1.0 0.0\n";
constexpr const char* kIns =
    "1268139860554795776 49.0113716292 8.3642036401 115.8571701050 -4913.8186204098 "
    "-1208.8158587134 115.8571701050 -0.0417560000 2.0756449215 -0.0735916732\n"
    "1268139860656664320 49.0113707218 8.3642208640 115.8716583252 -4912.5599617088 "
    "-1208.9272795338 115.8716583252 -0.0412400000 2.0756549215 -0.0723026732\n"
    "1268139860766353408 49.0113697591 8.3642397954 115.8946380615 -4911.1764934013 "
    "-1209.0458949450 115.8946380615 -0.0404520000 2.0745499215 -0.0709696732\n";

/// "karlsruhe" with insdata.txt, "karlsruhe-images" with a calib.txt without roi.
vtr::fuzz::Recordings& recordings() {
  static vtr::fuzz::Recordings r = [] {
    vtr::fuzz::Recordings made({"karlsruhe/images", "karlsruhe-images/images"},
                               {{"karlsruhe/calib.txt", kCalib},
                                {"karlsruhe/insdata.txt", kIns},
                                {"karlsruhe-images/calib.txt", kCalibWithoutRoi}});
    const cv::Mat image(6, 8, CV_8UC1, cv::Scalar(128));
    for (const char* recording : {"karlsruhe", "karlsruhe-images"})
      for (const char* name : {"I1_000000.png", "I1_000001.png", "I1_000002.png", "I2_000000.png",
                               "I2_000001.png", "I2_000002.png"})
        cv::imwrite((made.root(recording) / "images" / name).string(), image);
    return made;
  }();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vtr::fuzz::writeSeedsIfAsked(recordings());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vtr::fuzz::fuzzRecording(recordings(), data, size, "karlsruhe", "karlsruhe-images",
                                  [](const auto& root) { return vtr::io::openKarlsruhe(root); });
}
