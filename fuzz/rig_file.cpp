// Fuzz target: the rig file reader (io/rig_file.hpp), through the file as --rig reads it (the
// size-capped readTextFile, one YAML document). A rig read back is written and read again:
// the round trip must give the same rig.
#include "vtr/io/rig_file.hpp"

#include "fuzz_support.hpp"
#include "vtr/io/stereo_dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vtr::io::DatasetError;
  const auto file = vtr::fuzz::writeScratchFile("rig.yaml", data, size);
  vtr::io::RigFile rig;
  if (!vtr::fuzz::readsOrRefuses<DatasetError>([&] { rig = vtr::io::readRigFile(file); },
                                               file.string()))
    return 0;
  const auto copy = vtr::fuzz::scratchDir() / "written.yaml";
  vtr::io::RigFile back;
  vtr::fuzz::mustSucceed(
      [&] {
        vtr::io::writeRigFile(copy, rig);
        back = vtr::io::readRigFile(copy);
      },
      "writing and reading back a rig that was read");
  if (!vtr::camera::sameRig(rig.rig, back.rig, 0.0) || rig.frames != back.frames ||
      rig.T_v_c.has_value() != back.T_v_c.has_value() ||
      (rig.T_v_c && !rig.T_v_c->isApprox(*back.T_v_c, 0.0)) ||
      rig.raw.has_value() != back.raw.has_value())
    vtr::fuzz::finding("the rig changed in a write and read back");
  return 0;
}
