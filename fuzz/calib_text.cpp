// Fuzz target: the text parsers of the dataset readers (io/dataset_files.hpp,
// io/kitti_raw_dataset.hpp): parseNumbers on the input, readCalibText and calibValue on it as
// a KITTI-style calibration file, and parseKittiTimestamp on each of its lines.
#include <sstream>

#include "fuzz_support.hpp"
#include "vtr/io/dataset_files.hpp"
#include "vtr/io/kitti_raw_dataset.hpp"
#include "vtr/io/stereo_dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vtr::io::DatasetError;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<double> numbers;
  if (vtr::io::parseNumbers(text, &numbers))
    for (const double x : numbers)
      if (!std::isfinite(x)) vtr::fuzz::finding("parseNumbers gave a non-finite number");

  const auto file = vtr::fuzz::writeScratchFile("calib.txt", text);
  vtr::io::CalibText calib;
  if (vtr::fuzz::readsOrRefuses<DatasetError>([&] { calib = vtr::io::readCalibText(file); },
                                              file.string())) {
    for (const auto& entry : calib.numbers) {
      for (const std::size_t count : {entry.second.size(), std::size_t{12}})
        vtr::fuzz::readsOrRefuses<DatasetError>(
            [&] { vtr::io::calibValue(calib, entry.first, count, file); }, file.string());
      if (entry.second.size() == 12 || entry.second.size() == 16)
        vtr::io::transformFromRowMajor(entry.second);
    }
    for (const auto& entry : calib.text)
      vtr::fuzz::readsOrRefuses<DatasetError>(
          [&] { vtr::io::calibValue(calib, entry.first, 1, file); }, file.string());
  }

  std::istringstream lines(text);
  std::string line;
  for (int i = 1; std::getline(lines, line); ++i) {
    const std::string where = "timestamps.txt:" + std::to_string(i);
    vtr::fuzz::readsOrRefuses<DatasetError>([&] { vtr::io::parseKittiTimestamp(line, where); },
                                            where);
  }
  return 0;
}
