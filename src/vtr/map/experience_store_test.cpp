// Passes and experiences in the map store (format version 2): the teach pass, appending and
// loading experiences exactly, refusals that leave the store unchanged, usefulness
// bookkeeping and the cap that drops the least useful experience (never the teach).
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <limits>
#include <string>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/map/testing/test_dir.hpp"

namespace vtr::map {
namespace {

namespace fs = std::filesystem;
using testing::storeErrorOf;
using testing::syntheticExperience;
using testing::syntheticSubmap;

constexpr int kSubmaps = 3;

class ExperienceStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = dir_ / "route.vtrmap";
    MapMetadata m;
    m.rig = {500, 500, 320, 240, 0.12, 640, 480};
    m.source = "experience test";
    MapStore store = MapStore::create(file_, m);
    for (int i = 0; i < kSubmaps; ++i) store.writeSubmap(syntheticSubmap(SubmapId{i}, 200));
    store.finish();
  }

  static PassInfo repeat(const std::string& label) {
    PassInfo p;
    p.label = label;
    p.changes = "gravel";
    p.direction = PassDirection::kReverse;
    return p;
  }

  testing::TestDir dir_{"vtr_experience_store_test"};
  fs::path file_;
};

void expectSameExperience(const SubmapExperience& a, const SubmapExperience& b) {
  EXPECT_EQ(a.pass, b.pass);
  EXPECT_EQ(a.submap, b.submap);
  EXPECT_EQ(a.landmarks_m, b.landmarks_m);
  ASSERT_EQ(a.descriptors.size(), b.descriptors.size());
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_L1), 0.0);
  EXPECT_EQ(a.observations, b.observations);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.localized_fraction, b.localized_fraction);
}

TEST_F(ExperienceStoreTest, ANewStoreHasTheTeachPassAsPassOne) {
  const MapStore store = MapStore::open(file_);
  EXPECT_EQ(store.formatVersion(), 2);
  const std::vector<PassInfo> passes = store.listPasses();
  ASSERT_EQ(passes.size(), 1u);
  EXPECT_EQ(passes[0].id, kTeachPass);
  EXPECT_EQ(passes[0].kind, PassKind::kTeach);
  EXPECT_EQ(passes[0].state, PassState::kFinished);
  EXPECT_EQ(passes[0].started_utc, store.metadata().created_utc);
  EXPECT_EQ(passes[0].finished_utc, store.metadata().completed_utc);
  EXPECT_EQ(passes[0].localized_fraction, 1.0);
  // Synthetic submaps hold frames 10 i .. 10 i + 10: each overlaps the next in one pose, so
  // the teach length is every reference path in full (10 steps of ~0.5 m each).
  double length = 0.0;
  for (int i = 0; i < kSubmaps; ++i) {
    const Submap s = store.loadSubmap(SubmapId{i});
    for (std::size_t k = 1; k < s.reference.size(); ++k)
      length +=
          (s.reference[k].T_p_v.translation() - s.reference[k - 1].T_p_v.translation()).norm();
  }
  EXPECT_GT(length, 15.0);
  EXPECT_NEAR(passes[0].length_m, length, 1e-9);
  EXPECT_TRUE(store.listExperiences().empty());
  EXPECT_TRUE(store.loadExperiences(SubmapId{0}).empty());
}

TEST_F(ExperienceStoreTest, AppendedExperiencesLoadExactlyNewestFirst) {
  std::vector<SubmapExperience> written;
  PassId first, second;
  {
    MapStore store = MapStore::openForExperiences(file_);
    first = store.beginPass(repeat("morning"));
    second = store.beginPass(repeat("dusk"));
    EXPECT_EQ(first, PassId{2});
    EXPECT_EQ(second, PassId{3});
    for (PassId pass : {first, second})
      for (int i = 0; i < kSubmaps; ++i) {
        written.push_back(syntheticExperience(SubmapId{i}, pass, 150 + 10 * i));
        EXPECT_TRUE(store.appendExperience(written.back()).empty());
      }
    store.finishPass(first, {12.5, 0.97});
    store.abortPass(second, "stopped by the operator");
  }
  EXPECT_FALSE(fs::exists(file_.string() + "-wal"));  // a single file again
  const MapStore store = MapStore::open(file_);
  const std::vector<SubmapExperience> loaded = store.loadExperiences(SubmapId{1});
  ASSERT_EQ(loaded.size(), 2u);
  expectSameExperience(loaded[0], written[4]);  // pass 3, submap 1
  expectSameExperience(loaded[1], written[1]);  // pass 2, submap 1
  EXPECT_EQ(loaded[0].created_utc.size(), 20u);
  expectSameExperience(store.loadExperience(SubmapId{2}, first), written[2]);
  EXPECT_NE(storeErrorOf([&] {
              store.loadExperience(SubmapId{2}, PassId{9});
            }).find(": has no experience of pass 9 in submap 2"),
            std::string::npos);
  const std::vector<ExperienceInfo> infos = store.listExperiences(SubmapId{2});
  ASSERT_EQ(infos.size(), 2u);
  EXPECT_EQ(infos[0].pass, second);
  EXPECT_EQ(infos[0].landmark_count, 170);
  EXPECT_EQ(infos[0].bytes, 170 * (12 + 32 + 2));
  EXPECT_EQ(infos[0].frame_count, written[5].frame_count);
  EXPECT_EQ(infos[0].usage.times_selected, 0);
  EXPECT_EQ(store.listExperiences().size(), 6u);
  const std::vector<PassInfo> passes = store.listPasses();
  ASSERT_EQ(passes.size(), 3u);
  EXPECT_EQ(passes[1].label, "morning");
  EXPECT_EQ(passes[1].changes, "gravel");
  EXPECT_EQ(passes[1].direction, PassDirection::kReverse);
  EXPECT_EQ(passes[1].state, PassState::kFinished);
  EXPECT_EQ(passes[1].length_m, 12.5);
  EXPECT_EQ(passes[1].localized_fraction, 0.97);
  EXPECT_EQ(passes[1].finished_utc.size(), 20u);
  EXPECT_EQ(passes[2].state, PassState::kAborted);
  EXPECT_EQ(passes[2].note, "stopped by the operator");
  // The teach submaps are untouched.
  const Submap teach = store.loadSubmap(SubmapId{1});
  EXPECT_EQ(teach.landmarks_m, syntheticSubmap(SubmapId{1}, 200).landmarks_m);
}

TEST_F(ExperienceStoreTest, BadWritesAreRefusedAndChangeNothing) {
  MapStore store = MapStore::openForExperiences(file_);
  const PassId pass = store.beginPass(repeat("r"));
  store.appendExperience(syntheticExperience(SubmapId{0}, pass, 20));
  const auto refused = [&](SubmapExperience e, const std::string& expected) {
    const std::string error = storeErrorOf([&] { store.appendExperience(e); });
    EXPECT_NE(error.find(file_.string()), std::string::npos) << error;
    EXPECT_NE(error.find(expected), std::string::npos) << error;
  };
  refused(syntheticExperience(SubmapId{0}, pass, 20), "it is already stored");
  refused(syntheticExperience(SubmapId{7}, pass, 20),
          "cannot store experience of pass 2 in submap 7: there is no submap 7");
  refused(syntheticExperience(SubmapId{1}, PassId{5}, 20), "there is no pass 5");
  refused(syntheticExperience(SubmapId{1}, kTeachPass, 20), "the teach's landmarks are");
  SubmapExperience nan = syntheticExperience(SubmapId{1}, pass, 20);
  nan.landmarks_m(1, 3) = std::numeric_limits<float>::quiet_NaN();
  refused(nan, "landmark_positions holds a non-finite number");
  SubmapExperience short_obs = syntheticExperience(SubmapId{1}, pass, 20);
  short_obs.observations.pop_back();
  refused(short_obs, "differ in count");
  SubmapExperience wide = syntheticExperience(SubmapId{1}, pass, 20);
  wide.descriptors = cv::Mat(20, 64, CV_8U, cv::Scalar(1));
  refused(wide, "descriptors of 64 bytes, the store holds 32");
  SubmapExperience fraction = syntheticExperience(SubmapId{1}, pass, 20);
  fraction.localized_fraction = 1.5;
  refused(fraction, "localized_fraction is not in [0, 1]");
  EXPECT_NE(storeErrorOf([&] {
              store.finishPass(pass, {-1.0, 0.5});
            }).find("length_m is invalid"),
            std::string::npos);
  PassInfo teach = repeat("teach again");
  teach.kind = PassKind::kTeach;
  EXPECT_NE(storeErrorOf([&] { store.beginPass(teach); }).find("cannot begin a teach pass"),
            std::string::npos);
  store.finishPass(pass, {3.0, 1.0});
  refused(syntheticExperience(SubmapId{1}, pass, 20), "pass 2 is finished");
  EXPECT_NE(storeErrorOf([&] {
              store.finishPass(pass, {3.0, 1.0});
            }).find("pass 2 is finished"),
            std::string::npos);
  EXPECT_NE(storeErrorOf([&] { store.abortPass(kTeachPass, "no"); }).find("pass 1 is the teach"),
            std::string::npos);
  EXPECT_EQ(store.listExperiences().size(), 1u);
  EXPECT_EQ(store.listPasses().size(), 2u);
  // A read-only store refuses every write.
  MapStore read_only = MapStore::open(file_);
  EXPECT_NE(storeErrorOf([&] { read_only.beginPass(repeat("x")); }).find("opened read-only"),
            std::string::npos);
  EXPECT_NE(storeErrorOf([&] { read_only.recordUse(SubmapId{0}, pass, true); }).find("read-only"),
            std::string::npos);
  EXPECT_NE(storeErrorOf([&] {
              MapStore::openForExperiences(file_, {.max_per_submap = 0});
            }).find("max_per_submap must be at least 1"),
            std::string::npos);
}

TEST_F(ExperienceStoreTest, RecordUseCountsUsesAndSkipsTheTeachAndUnknownOnes) {
  MapStore store = MapStore::openForExperiences(file_);
  const PassId pass = store.beginPass(repeat("r"));
  store.appendExperience(syntheticExperience(SubmapId{0}, pass, 10));
  store.appendExperience(syntheticExperience(SubmapId{1}, pass, 10));
  const std::vector<ExperienceUse> uses = {
      {SubmapId{0}, pass, true},  {SubmapId{0}, pass, false},      {SubmapId{0}, pass, true},
      {SubmapId{1}, pass, false}, {SubmapId{0}, kTeachPass, true}, {SubmapId{2}, pass, true}};
  EXPECT_EQ(store.recordUse(uses), 4u);
  store.recordUse(SubmapId{1}, pass, true);
  const std::vector<ExperienceInfo> infos = store.listExperiences();
  ASSERT_EQ(infos.size(), 2u);
  EXPECT_EQ(infos[0].usage.times_selected, 3);
  EXPECT_EQ(infos[0].usage.times_contributed, 2);
  EXPECT_EQ(infos[0].usage.last_used_utc.size(), 20u);
  EXPECT_EQ(infos[1].usage.times_selected, 2);
  EXPECT_EQ(infos[1].usage.times_contributed, 1);
  EXPECT_DOUBLE_EQ(usefulness(infos[0].usage), 3.0 / 5.0);
}

TEST(LeastUseful, LowestScoreThenOldestAndNeverTheTeach) {
  const auto info = [](std::int64_t pass, std::int64_t selected, std::int64_t contributed) {
    ExperienceInfo e;
    e.pass = PassId{pass};
    e.usage.times_selected = selected;
    e.usage.times_contributed = contributed;
    return e;
  };
  EXPECT_EQ(leastUseful({}), std::nullopt);
  EXPECT_EQ(leastUseful({info(1, 100, 0)}), std::nullopt);  // the teach only
  EXPECT_EQ(leastUseful({info(1, 100, 0), info(4, 0, 0), info(3, 0, 0)}), PassId{3});
  EXPECT_EQ(leastUseful({info(2, 4, 4), info(3, 4, 0), info(5, 0, 0)}), PassId{3});
  // 1 of 2 scores (1 + 1) / (2 + 2) = 1/2, as never used: the older goes.
  EXPECT_EQ(leastUseful({info(6, 0, 0), info(5, 2, 1)}), PassId{5});
  EXPECT_EQ(leastUseful({info(6, 0, 0), info(5, 2, 2)}), PassId{6});
  EXPECT_DOUBLE_EQ(usefulness(ExperienceUsage{}), 0.5);
  EXPECT_DOUBLE_EQ(usefulness({10, 10, ""}), 11.0 / 12.0);
  EXPECT_DOUBLE_EQ(usefulness({10, 0, ""}), 1.0 / 12.0);
}

TEST_F(ExperienceStoreTest, TheCapDropsTheLeastUsefulNeverTheTeachNorTheNewOne) {
  MapStore store = MapStore::openForExperiences(file_, {.max_per_submap = 3});
  std::vector<PassId> passes;
  for (int p = 0; p < 6; ++p) passes.push_back(store.beginPass(repeat("p" + std::to_string(p))));
  const SubmapId s{1};
  for (int p = 0; p < 3; ++p) store.appendExperience(syntheticExperience(s, passes[p], 30));
  // passes[0] always helped, passes[1] was selected and never helped, passes[2] never used.
  for (int k = 0; k < 4; ++k) {
    store.recordUse(s, passes[0], true);
    store.recordUse(s, passes[1], false);
  }
  EXPECT_EQ(store.appendExperience(syntheticExperience(s, passes[3], 30)),
            std::vector<PassId>{passes[1]});
  // Left: passes[0] (5/6), passes[2] and passes[3] (1/2 each): the older of the tie goes.
  EXPECT_EQ(store.appendExperience(syntheticExperience(s, passes[4], 30)),
            std::vector<PassId>{passes[2]});
  std::vector<SubmapExperience> left = store.loadExperiences(s);
  ASSERT_EQ(left.size(), 3u);
  EXPECT_EQ(left[0].pass, passes[4]);
  EXPECT_EQ(left[1].pass, passes[3]);
  EXPECT_EQ(left[2].pass, passes[0]);
  EXPECT_EQ(left[2].usage.times_selected, 4);
  expectSameExperience(left[0], syntheticExperience(s, passes[4], 30));
  // The one being written is never dropped, even when it is the least useful by score:
  // make the others look excellent.
  for (int k = 0; k < 20; ++k) store.recordUse(s, passes[3], true);
  EXPECT_EQ(store.appendExperience(syntheticExperience(s, passes[5], 30)),
            std::vector<PassId>{passes[4]});
  // The teach submap and the other submaps are untouched.
  EXPECT_EQ(store.loadSubmap(s).landmarks_m, syntheticSubmap(s, 200).landmarks_m);
  EXPECT_EQ(store.listExperiences(SubmapId{0}).size(), 0u);
  EXPECT_EQ(store.listExperiences(s).size(), 3u);
  EXPECT_EQ(store.submapCount(), 3u);
}

TEST_F(ExperienceStoreTest, ACapOfOneKeepsOnlyTheNewest) {
  MapStore store = MapStore::openForExperiences(file_, {.max_per_submap = 1});
  for (int p = 0; p < 4; ++p) {
    const PassId pass = store.beginPass(repeat("p"));
    store.appendExperience(syntheticExperience(SubmapId{0}, pass, 5));
    store.finishPass(pass, {1.0, 1.0});
    const std::vector<ExperienceInfo> infos = store.listExperiences(SubmapId{0});
    ASSERT_EQ(infos.size(), 1u);
    EXPECT_EQ(infos[0].pass, pass);
  }
  EXPECT_EQ(store.listPasses().size(), 5u);  // passes stay, only experiences are dropped
}

}  // namespace
}  // namespace vtr::map
