#include "vtr/io/file_stereo_dataset.hpp"

#include "vtr/io/dataset_files.hpp"

namespace vtr::io {

FileStereoDataset::FileStereoDataset(DatasetContents contents) : c_(std::move(contents)) {
  const std::string where = c_.root.string();
  checkRig(c_.rig, where);
  if (c_.left_files.size() != c_.right_files.size()) {
    throw DatasetError(where +
                       ": left/right count mismatch: " + std::to_string(c_.left_files.size()) +
                       " left images, " + std::to_string(c_.right_files.size()) + " right images");
  }
  if (c_.left_files.empty()) throw DatasetError(where + ": no frames");
  if (c_.timestamps.size() != c_.left_files.size()) {
    throw DatasetError(where + ": " + std::to_string(c_.timestamps.size()) + " timestamps for " +
                       std::to_string(c_.left_files.size()) + " frames");
  }
  if (c_.ground_truth && c_.ground_truth->T_w_c.size() != c_.left_files.size()) {
    throw DatasetError(where + ": ground truth (" + c_.ground_truth->source + ") has " +
                       std::to_string(c_.ground_truth->T_w_c.size()) + " poses for " +
                       std::to_string(c_.left_files.size()) + " frames");
  }
  for (std::size_t i = 0; i < c_.left_files.size(); ++i) {
    requireFile(c_.left_files[i], "left frame");
    requireFile(c_.right_files[i], "right frame");
  }
}

void FileStereoDataset::checkIndex(std::size_t i) const {
  if (i >= size()) {
    throw DatasetError(c_.root.string() + ": frame " + std::to_string(i) + " out of range (" +
                       std::to_string(size()) + " frames)");
  }
}

double FileStereoDataset::timestamp(std::size_t i) const {
  checkIndex(i);
  return c_.timestamps[i];
}

camera::StereoPair FileStereoDataset::load(std::size_t i) const {
  checkIndex(i);
  const cv::Size size = c_.rectify ? c_.rectify->in_size : cv::Size(c_.rig.width, c_.rig.height);
  camera::StereoPair out;
  if (c_.side_by_side) {
    const cv::Mat both = readGrayImage(c_.left_files[i], {2 * size.width, size.height});
    out.left = both.colRange(0, size.width).clone();
    out.right = both.colRange(size.width, 2 * size.width).clone();
  } else {
    out.left = readGrayImage(c_.left_files[i], size);
    out.right = readGrayImage(c_.right_files[i], size);
  }
  out.stamp = c_.timestamps[i];
  if (c_.rectify) {
    cv::Mat left, right;
    c_.rectify->apply(out.left, out.right, &left, &right);
    out.left = left;
    out.right = right;
  }
  return out;
}

}  // namespace vtr::io
