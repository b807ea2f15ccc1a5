// The kill test for experiences: a child process runs repeat passes that store an
// experience per submap (with a cap that drops old ones) and is killed with SIGKILL at a
// random moment; the store must then open (quick_check ok) with the teach submaps
// untouched and exactly the passes and experiences of every write that returned, plus at
// most the one in flight, each complete. A second test kills a child upgrading a version-1
// map: the file is then version 1 as it was, or version 2 complete.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::map {
namespace {

using testing::syntheticExperience;
using testing::syntheticSubmap;

namespace fs = std::filesystem;

constexpr int kSubmaps = 4;
constexpr int kLandmarks = 1600;
constexpr int kCap = 3;

/// The child's writes, in order: per pass, begin, one experience per submap, finish.
struct Op {
  enum Kind { kBegin, kAppend, kFinish } kind;
  PassId pass;
  SubmapId submap;
};

Op opAt(int k) {
  constexpr int per_pass = kSubmaps + 2;
  const PassId pass{2 + k / per_pass};
  const int step = k % per_pass;
  if (step == 0) return {Op::kBegin, pass, {}};
  if (step == per_pass - 1) return {Op::kFinish, pass, {}};
  return {Op::kAppend, pass, SubmapId{step - 1}};
}

/// What the store holds after the first `ops` writes: pass states and, per submap, the
/// passes with an experience there (none is ever used, so the cap drops the oldest).
struct Expected {
  std::map<std::int64_t, PassState> passes;
  std::map<std::int64_t, std::set<std::int64_t>> experiences;
};

Expected expectedAfter(int ops) {
  Expected e;
  for (int k = 0; k < ops; ++k) {
    const Op op = opAt(k);
    if (op.kind == Op::kBegin) e.passes[op.pass.value] = PassState::kRunning;
    if (op.kind == Op::kFinish) e.passes[op.pass.value] = PassState::kFinished;
    if (op.kind != Op::kAppend) continue;
    std::set<std::int64_t>& here = e.experiences[op.submap.value];
    here.insert(op.pass.value);
    if (static_cast<int>(here.size()) > kCap) here.erase(here.begin());
  }
  return e;
}

Expected stored(const MapStore& store) {
  Expected e;
  for (const PassInfo& p : store.listPasses())
    if (p.id != kTeachPass) e.passes[p.id.value] = p.state;
  for (const ExperienceInfo& x : store.listExperiences())
    e.experiences[x.submap.value].insert(x.pass.value);
  return e;
}

bool operator==(const Expected& a, const Expected& b) {
  return a.passes == b.passes && a.experiences == b.experiences;
}

[[noreturn]] void repeatForever(const fs::path& file, int ack_fd) {
  try {
    MapStore store = MapStore::openForExperiences(file, {kCap});
    for (int k = 0;; ++k) {
      const Op op = opAt(k);
      if (op.kind == Op::kBegin) {
        PassInfo info;
        info.label = "kill test";
        if (store.beginPass(info) != op.pass) ::_exit(4);
      } else if (op.kind == Op::kAppend) {
        store.appendExperience(syntheticExperience(op.submap, op.pass, kLandmarks));
      } else {
        store.finishPass(op.pass, {10.0, 1.0});
      }
      const char ack = 1;
      if (::write(ack_fd, &ack, 1) != 1) ::_exit(3);
    }
  } catch (...) {
    ::_exit(2);
  }
}

/// Acknowledges once when it starts the upgrade, once when the upgrade returned.
[[noreturn]] void upgrade(const fs::path& file, int ack_fd) {
  try {
    const char ack = 1;
    if (::write(ack_fd, &ack, 1) != 1) ::_exit(3);
    MapStore::upgrade(file);
    if (::write(ack_fd, &ack, 1) != 1) ::_exit(3);
    ::pause();
  } catch (...) {
  }
  ::_exit(2);
}

/// Forks `child(file, ack_fd)`, waits for `wait_acks` acknowledgements, kills it
/// `delay_us` later; the number of writes acknowledged before it died.
template <typename Child>
int runAndKill(const fs::path& file, Child child, int wait_acks, int delay_us) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    child(file, fds[1]);
  }
  ::close(fds[1]);
  int acknowledged = 0;
  char ack;
  while (acknowledged < wait_acks && ::read(fds[0], &ack, 1) == 1) ++acknowledged;
  std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  while (::read(fds[0], &ack, 1) == 1) ++acknowledged;
  ::close(fds[0]);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the child ended by itself, status " << status;
  return acknowledged;
}

void expectTeachUntouched(const MapStore& store) {
  ASSERT_EQ(store.submapCount(), static_cast<std::size_t>(kSubmaps));
  for (int i = 0; i < kSubmaps; ++i) {
    const Submap loaded = store.loadSubmap(SubmapId{i});
    const Submap expected = syntheticSubmap(SubmapId{i}, 200);
    EXPECT_EQ(loaded.landmarks_m, expected.landmarks_m);
    EXPECT_EQ(cv::norm(loaded.descriptors, expected.descriptors, cv::NORM_L1), 0.0);
    EXPECT_EQ(loaded.observations, expected.observations);
    EXPECT_EQ(loaded.reference.size(), expected.reference.size());
  }
  EXPECT_EQ(store.edges().size(), static_cast<std::size_t>(kSubmaps - 1));
  const std::vector<PassInfo> passes = store.listPasses();
  ASSERT_FALSE(passes.empty());
  EXPECT_EQ(passes[0].kind, PassKind::kTeach);
  EXPECT_EQ(passes[0].state, PassState::kFinished);
}

void expectConsistent(const fs::path& file, int acknowledged, int trial) {
  const MapStore store = MapStore::open(file);  // checks quick_check
  expectTeachUntouched(store);
  const Expected found = stored(store);
  EXPECT_TRUE(found == expectedAfter(acknowledged) || found == expectedAfter(acknowledged + 1))
      << "trial " << trial << ": " << acknowledged << " writes acknowledged, "
      << found.passes.size() << " passes stored";
  for (const ExperienceInfo& info : store.listExperiences()) {
    const SubmapExperience loaded = store.loadExperience(info.submap, info.pass);
    const SubmapExperience expected = syntheticExperience(info.submap, info.pass, kLandmarks);
    ASSERT_EQ(loaded.landmarkCount(), static_cast<std::size_t>(kLandmarks));
    EXPECT_EQ(loaded.landmarks_m, expected.landmarks_m);
    EXPECT_EQ(cv::norm(loaded.descriptors, expected.descriptors, cv::NORM_L1), 0.0);
    EXPECT_EQ(loaded.observations, expected.observations);
    EXPECT_EQ(loaded.frame_count, expected.frame_count);
  }
}

class ExperienceKillTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vtr_experience_kill_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path teach(const std::string& name) const {
    const fs::path file = dir_ / name;
    MapMetadata metadata;
    metadata.rig = {500, 500, 320, 240, 0.12, 640, 480};
    metadata.source = "experience kill test";
    MapStore store = MapStore::create(file, metadata);
    for (int i = 0; i < kSubmaps; ++i) store.writeSubmap(syntheticSubmap(SubmapId{i}, 200));
    store.finish();
    return file;
  }
  fs::path dir_;
};

TEST_F(ExperienceKillTest, ExpectationsFollowTheCap) {
  const Expected after = expectedAfter(3 * (kSubmaps + 2) + 2);  // 3 passes, 1 experience
  EXPECT_EQ(after.passes.size(), 4u);
  EXPECT_EQ(after.passes.at(4), PassState::kFinished);
  EXPECT_EQ(after.passes.at(5), PassState::kRunning);
  EXPECT_EQ(after.experiences.at(0), (std::set<std::int64_t>{3, 4, 5}));
  EXPECT_EQ(after.experiences.at(1), (std::set<std::int64_t>{2, 3, 4}));
}

TEST_F(ExperienceKillTest, KilledRepeatKeepsEveryStoredExperienceAndNoPartialOne) {
  std::mt19937 rng(20240917);
  int total_acks = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const fs::path file = teach("route" + std::to_string(trial) + ".vtrmap");
    const int wait_acks = std::uniform_int_distribution<int>(1, 30)(rng);
    const int delay_us = std::uniform_int_distribution<int>(0, 4000)(rng);
    const int acknowledged = runAndKill(file, repeatForever, wait_acks, delay_us);
    ASSERT_GE(acknowledged, wait_acks);
    total_acks += acknowledged;
    expectConsistent(file, acknowledged, trial);
    // The store takes the next pass; the killed one stays "running".
    MapStore again = MapStore::openForExperiences(file, {kCap});
    const PassId next = again.beginPass(PassInfo{});
    again.appendExperience(syntheticExperience(SubmapId{0}, next, 10));
    again.finishPass(next, {1.0, 1.0});
    EXPECT_LE(again.listExperiences(SubmapId{0}).size(), static_cast<std::size_t>(kCap));
  }
  EXPECT_GE(total_acks, 12 * 2);
}

std::string fileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST_F(ExperienceKillTest, KilledUpgradeLeavesVersion1OrACompleteVersion2) {
  const fs::path v1 = fs::path(VTR_SOURCE_DIR) / "src/vtr/map/testdata/v1-small.vtrmap";
  const std::string original = fileBytes(v1);
  // How long an upgrade takes here: the kills land from its start to a little after its end.
  const fs::path timed = dir_ / "timed.vtrmap";
  fs::copy_file(v1, timed);
  const auto start = std::chrono::steady_clock::now();
  MapStore::upgrade(timed);
  const double upgrade_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  std::mt19937 rng(11);
  int old = 0, upgraded = 0, hot_journals = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const fs::path file = dir_ / ("old" + std::to_string(trial) + ".vtrmap");
    fs::copy_file(v1, file);
    const int delay_us =
        std::uniform_int_distribution<int>(0, static_cast<int>(1.5 * upgrade_us) + 100)(rng);
    const int acks = runAndKill(file, upgrade, 1, delay_us);
    hot_journals += fs::exists(file.string() + "-journal") ? 1 : 0;
    {
      // A read-only open works, rolling back a half-written upgrade first.
      const MapStore store = MapStore::open(file);  // checks quick_check and the tables
      if (acks == 2) {
        EXPECT_EQ(store.formatVersion(), 2) << "trial " << trial << ": the upgrade had returned";
      }
      ASSERT_EQ(store.listPasses().size(), 1u);
      EXPECT_EQ(store.listPasses()[0].kind, PassKind::kTeach);
      EXPECT_EQ(store.submapCount(), 4u);
      if (store.formatVersion() == 1) ++old;
      if (store.formatVersion() == 2) ++upgraded;
    }
    if (MapStore::open(file).formatVersion() == 1) {
      EXPECT_EQ(fileBytes(file), original) << "trial " << trial;
    }
    // Either way the next writer finds a complete version-2 map.
    const MapStore store = MapStore::openForExperiences(file);
    EXPECT_EQ(store.listPasses().size(), 1u);
    EXPECT_EQ(store.submapCount(), 4u);
    EXPECT_EQ(store.loadSubmap(SubmapId{3}).landmarkCount(), 1600u);
  }
  std::printf(
      "upgrade %.0f us; killed upgrades: %d left version 1, %d version 2, %d hot journals\n",
      upgrade_us, old, upgraded, hot_journals);
  EXPECT_EQ(old + upgraded, 16);
}

}  // namespace
}  // namespace vtr::map
