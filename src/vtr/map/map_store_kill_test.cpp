// The kill test: a child process teaches submaps into a store in a loop and is
// killed with SIGKILL at a random moment; the store must then open and hold
// every submap whose write had returned, complete and consistent, and nothing
// partial.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::map {
namespace {

using testing::syntheticSubmap;

namespace fs = std::filesystem;

constexpr int kLandmarks = 2000;

[[noreturn]] void teachForever(const fs::path& file, int ack_fd) {
  try {
    MapMetadata metadata;
    metadata.rig = {500, 500, 320, 240, 0.12, 640, 480};
    metadata.source = "kill test";
    MapStore store = MapStore::create(file, metadata);
    for (int i = 0;; ++i) {
      store.writeSubmap(syntheticSubmap(SubmapId{i}, kLandmarks));
      const char ack = 1;
      if (::write(ack_fd, &ack, 1) != 1) ::_exit(3);
    }
  } catch (...) {
    ::_exit(2);
  }
}

struct KillResult {
  int acknowledged = 0;  ///< submaps whose write returned before the kill
};

/// Forks a teaching child, waits for `wait_acks` acknowledged submaps, then
/// kills it `delay_us` later.
KillResult runAndKill(const fs::path& file, int wait_acks, int delay_us) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    teachForever(file, fds[1]);
  }
  ::close(fds[1]);
  KillResult result;
  char ack;
  while (result.acknowledged < wait_acks && ::read(fds[0], &ack, 1) == 1) ++result.acknowledged;
  std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  // Acks written before the kill but not read yet also count as finished submaps.
  while (::read(fds[0], &ack, 1) == 1) ++result.acknowledged;
  ::close(fds[0]);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the child ended by itself, status " << status;
  return result;
}

void expectConsistent(const fs::path& file, int acknowledged, int trial) {
  const MapStore store = MapStore::open(file);
  const auto count = static_cast<int>(store.submapCount());
  EXPECT_GE(count, acknowledged) << "trial " << trial;
  EXPECT_LE(count, acknowledged + 1) << "trial " << trial;  // at most the one in flight
  for (int i = 0; i < count; ++i) {
    const Submap loaded = store.loadSubmap(SubmapId{i});
    const Submap expected = syntheticSubmap(SubmapId{i}, kLandmarks);
    ASSERT_EQ(loaded.landmarkCount(), static_cast<std::size_t>(kLandmarks));
    EXPECT_EQ(loaded.landmarks_m, expected.landmarks_m);
    EXPECT_EQ(cv::norm(loaded.descriptors, expected.descriptors, cv::NORM_L1), 0.0);
    EXPECT_EQ(loaded.observations, expected.observations);
    EXPECT_EQ(loaded.reference.size(), expected.reference.size());
  }
  const std::vector<SubmapEdge> edges = store.edges();
  EXPECT_EQ(static_cast<int>(edges.size()), std::max(count - 1, 0));
  for (const SubmapEdge& e : edges) {
    EXPECT_EQ(e.to.value, e.from.value + 1);
    EXPECT_LT(e.to.value, count);
  }
}

class MapStoreKillTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vtr_map_kill_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MapStoreKillTest, KilledTeachKeepsEveryFinishedSubmapAndNoPartialOne) {
  std::mt19937 rng(20100503);
  int total_acks = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const fs::path file = dir_ / ("route" + std::to_string(trial) + ".vtrmap");
    const int wait_acks = std::uniform_int_distribution<int>(1, 15)(rng);
    const int delay_us = std::uniform_int_distribution<int>(0, 4000)(rng);
    const KillResult result = runAndKill(file, wait_acks, delay_us);
    ASSERT_GE(result.acknowledged, wait_acks);
    total_acks += result.acknowledged;
    expectConsistent(file, result.acknowledged, trial);
  }
  EXPECT_GE(total_acks, 12);
}

TEST_F(MapStoreKillTest, KillDuringCreateLeavesNoRouteOrAnEmptyValidOne) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    const fs::path file = dir_ / ("early" + std::to_string(trial) + ".vtrmap");
    runAndKill(file, 0, std::uniform_int_distribution<int>(0, 3000)(rng));
    if (!fs::exists(file)) continue;  // killed before the store was created
    expectConsistent(file, 0, trial);
  }
}

}  // namespace
}  // namespace vtr::map
