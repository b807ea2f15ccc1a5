// MapStore from several threads at once (the repeat pipeline loads the next submap on a
// std::async thread while the main thread may read the store): every call returns the
// right data and nothing throws. Without the store's mutex the concurrent loads share one
// prepared statement and most of them fail. TSan checks vtr's side only: it does not see
// inside libsqlite3.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::map {
namespace {

namespace fs = std::filesystem;
using testing::syntheticExperience;
using testing::syntheticSubmap;

constexpr int kSubmaps = 6;
constexpr int kLandmarks = 300;

class MapStoreThreadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() /
            ("vtr_map_store_thread_test_" + std::to_string(::getpid()) + ".vtrmap");
    fs::remove(file_);
    MapMetadata m;
    m.rig = {500, 500, 320, 240, 0.12, 640, 480};
    m.source = "thread test";
    MapStore store = MapStore::create(file_, m);
    for (int i = 0; i < kSubmaps; ++i) store.writeSubmap(syntheticSubmap(SubmapId{i}, kLandmarks));
    store.finish();
  }
  void TearDown() override { fs::remove(file_); }
  fs::path file_;
};

/// Runs `threads` threads that each call `work(thread, iteration)` `iterations` times; the
/// number of calls that returned false or threw.
template <typename Work>
int failures(int threads, int iterations, Work work) {
  std::atomic<int> failed{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int i = 0; i < iterations; ++i) {
        try {
          if (!work(t, i)) ++failed;
        } catch (const std::exception&) {
          ++failed;
        }
      }
    });
  for (std::thread& thread : pool) thread.join();
  return failed.load();
}

TEST_F(MapStoreThreadTest, ConcurrentLoadsReturnTheRightSubmaps) {
  std::vector<Submap> expected;
  for (int i = 0; i < kSubmaps; ++i) expected.push_back(syntheticSubmap(SubmapId{i}, kLandmarks));
  const MapStore store = MapStore::open(file_);
  EXPECT_EQ(failures(4, 40,
                     [&](int t, int i) {
                       const Submap& e = expected[static_cast<std::size_t>((t + i) % kSubmaps)];
                       const Submap s = store.loadSubmap(e.id);
                       return s.id == e.id && s.landmarks_m == e.landmarks_m &&
                              s.observations == e.observations && s.reference.size() == 11u;
                     }),
            0);
}

TEST_F(MapStoreThreadTest, ListingsWhileAnotherThreadLoads) {
  const MapStore store = MapStore::open(file_);
  EXPECT_EQ(failures(3, 40,
                     [&](int t, int i) {
                       if (t == 0)
                         return store.loadSubmap(SubmapId{i % kSubmaps}).landmarkCount() == 300u;
                       if (t == 1)
                         return store.listSubmaps().size() == 6u && store.submapCount() == 6u;
                       return store.edges().size() == 5u &&
                              store.metadata().source == "thread test";
                     }),
            0);
}

TEST_F(MapStoreThreadTest, ExperiencesWrittenWhileOtherThreadsLoadAndRecordUses) {
  MapStore store = MapStore::openForExperiences(file_, {3});
  PassInfo info;
  info.label = "threads";
  const PassId first = store.beginPass(info);
  for (int i = 0; i < kSubmaps; ++i)
    store.appendExperience(syntheticExperience(SubmapId{i}, first, kLandmarks));
  store.finishPass(first, {5.0, 1.0});
  const PassId pass = store.beginPass(info);
  EXPECT_EQ(failures(4, 30,
                     [&](int t, int i) {
                       const SubmapId id{i % kSubmaps};
                       if (t == 0) {  // the writer: one new experience per submap
                         if (i >= kSubmaps) return true;
                         store.appendExperience(syntheticExperience(id, pass, kLandmarks));
                         return true;
                       }
                       if (t == 1) return store.loadSubmap(id).landmarkCount() == 300u;
                       if (t == 2) {
                         const std::vector<SubmapExperience> loaded = store.loadExperiences(id);
                         return !loaded.empty() && loaded.size() <= 2u &&
                                loaded.back().pass == first &&
                                loaded.back().landmarks_m ==
                                    syntheticExperience(id, first, kLandmarks).landmarks_m;
                       }
                       store.recordUse(id, first, i % 2 == 0);
                       return store.listExperiences(id).size() <= 2u;
                     }),
            0);
  store.finishPass(pass, {5.0, 1.0});
  std::int64_t selected = 0;
  for (const ExperienceInfo& e : store.listExperiences()) selected += e.usage.times_selected;
  EXPECT_EQ(store.listExperiences().size(), 2u * kSubmaps);
  EXPECT_EQ(selected, 30);
}

}  // namespace
}  // namespace vtr::map
