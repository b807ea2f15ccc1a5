#include "vtr/io/stereo_dataset.hpp"

#include "vtr/io/euroc_dataset.hpp"
#include "vtr/io/karlsruhe_dataset.hpp"
#include "vtr/io/kitti_raw_dataset.hpp"
#include "vtr/io/vtr_dataset.hpp"

namespace vtr::io {

std::unique_ptr<StereoDataset> openDataset(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::exists(dir))
    throw DatasetError(dir.string() + ": not a stereo dataset: folder not found");
  if (!fs::is_directory(dir)) {
    throw DatasetError(dir.string() + ": not a stereo dataset: not a folder");
  }
  if (looksLikeVtrDataset(dir)) return openVtrDataset(dir);
  if (findKittiSyncFolder(dir)) return openKittiRaw(dir);
  if (looksLikeEuroc(dir)) return openEuroc(dir);
  if (looksLikeKarlsruhe(dir)) return openKarlsruhe(dir);
  throw DatasetError(dir.string() +
                     ": not a stereo dataset: expected rig.yaml + times.txt (vtr), image_00/ "
                     "(KITTI raw), mav0/cam0 (EuRoC) or calib.txt + images/ (Karlsruhe)");
}

}  // namespace vtr::io
