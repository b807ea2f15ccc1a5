#include "vtr/observers/resident_memory.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace vtr::observers {
namespace {

TEST(ResidentMemory, ReadsAStatusLineInMegabytes) {
  const std::string status = "Name:\tvtr\nVmHWM:\t  300000 kB\nVmRSS:\t  204800 kB\nThreads: 4\n";
  EXPECT_NEAR(*statusFieldMb(status, "VmRSS"), 204800 * 1024 / 1e6, 1e-9);
  EXPECT_NEAR(*statusFieldMb(status, "VmHWM"), 300000 * 1024 / 1e6, 1e-9);
  EXPECT_FALSE(statusFieldMb(status, "VmSwap"));
  EXPECT_FALSE(statusFieldMb("VmRSS: many\n", "VmRSS"));
  EXPECT_FALSE(statusFieldMb("VmRSS:\t 12 MB\n", "VmRSS"));
}

TEST(ResidentMemory, GrowsWithWhatThisProcessTouches) {
  const double before = residentMb().value();
  EXPECT_GT(before, 0.5);
  std::vector<char> block(64 << 20, 1);  // 64 MiB, every page written
  const double after = residentMb().value();
  EXPECT_GT(after - before, 50.0) << int(block[block.size() / 2]);
}

}  // namespace
}  // namespace vtr::observers
