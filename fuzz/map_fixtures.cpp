#include "map_fixtures.hpp"

#include <sqlite3.h>

#include <stdexcept>
#include <string>

namespace vtr::fuzz {
namespace {

constexpr int kLandmarks = 4;
constexpr int kDescriptorBytes = 32;

cv::Mat descriptors(int rows, int seed) {
  cv::Mat d(rows, kDescriptorBytes, CV_8U);
  for (int i = 0; i < d.rows * d.cols; ++i) d.data[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return d;
}

Eigen::Matrix3Xf landmarks(float offset) {
  Eigen::Matrix3Xf p(3, kLandmarks);
  for (int i = 0; i < kLandmarks; ++i) p.col(i) << offset + 0.5f * i, 1.0f - i, 0.1f * i;
  return p;
}

}  // namespace

std::vector<map::Submap> fixtureSubmaps() {
  std::vector<map::Submap> out;
  for (int k = 0; k < 3; ++k) {
    map::Submap s;
    s.id = map::SubmapId{k + 1};
    s.T_o_m.translation() = geometry::Vec3(2.0 * k, 0.0, 0.0);
    for (int j = 0; j < 3; ++j) {
      map::ReferencePose pose;
      pose.T_p_v.translation() = geometry::Vec3(0.5 * j, 0.0, 0.0);
      pose.frame_index = 4 * k + j;
      pose.timestamp = 0.1 * pose.frame_index;
      s.reference.push_back(pose);
    }
    s.path_length_m = 1.0;
    s.landmarks_m = landmarks(static_cast<float>(k));
    s.descriptors = descriptors(kLandmarks, k);
    s.observations = {1, 2, 3, 65535};
    s.plane.weighted_landmarks = 3;
    s.plane.weight_sum = 1.5;
    if (k > 0) {
      map::SubmapEdge edge{map::SubmapId{k}, s.id, geometry::Transform::Identity()};
      edge.T_from_to.translation() = geometry::Vec3(2.0, 0.0, 0.0);
      s.edges.push_back(edge);
    }
    out.push_back(s);
  }
  return out;
}

map::MapMetadata fixtureMetadata() {
  map::MapMetadata m;
  m.rig = {400.0, 400.0, 320.0, 240.0, 0.24, 640, 480};
  m.T_v_c.translation() = geometry::Vec3(0.0, 0.0, 1.2);
  m.config = "{odometry: {max_features: 500}}";
  m.created_utc = "2024-05-01T12:00:00Z";
  m.source = "fuzz fixture";
  m.descriptor_bytes = kDescriptorBytes;
  return m;
}

map::SubmapExperience fixtureExperience(map::SubmapId submap, map::PassId pass) {
  map::SubmapExperience e;
  e.pass = pass;
  e.submap = submap;
  e.created_utc = "2024-05-02T12:00:00Z";
  e.landmarks_m = landmarks(0.25f);
  e.descriptors = descriptors(kLandmarks, 100);
  e.observations = {2, 2, 5, 9};
  e.first_frame = 10;
  e.frame_count = 3;
  e.localized_fraction = 0.75;
  return e;
}

namespace {

void exec(sqlite3* db, const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : "?";
    sqlite3_free(message);
    throw std::runtime_error("fixture store: " + sql + ": " + text);
  }
}

/// Rewrites `file` in pages of `page_size` bytes and, for version 1, without the tables of
/// version 2.
void rewrite(const std::filesystem::path& file, int version, int page_size) {
  sqlite3* db = nullptr;
  if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("fixture store: cannot open " + file.string());
  }
  try {
    if (version == 1)
      exec(db,
           "DROP TABLE experiences; DROP TABLE passes; "
           "UPDATE meta SET value = '1' WHERE key = 'format_version'; PRAGMA user_version = 1");
    exec(db, "PRAGMA page_size = " + std::to_string(page_size) + "; VACUUM");
  } catch (...) {
    sqlite3_close(db);
    throw;
  }
  sqlite3_close(db);
}

}  // namespace

void makeFixtureStore(const std::filesystem::path& file, int version, int page_size) {
  std::filesystem::remove(file);
  {
    map::MapStore store = map::MapStore::create(file, fixtureMetadata());
    for (const map::Submap& submap : fixtureSubmaps()) store.writeSubmap(submap);
    store.finish();
  }
  if (version >= 2) {
    map::MapStore store = map::MapStore::openForExperiences(file);
    map::PassInfo pass;
    pass.label = "repeat 1";
    pass.started_utc = "2024-05-02T12:00:00Z";
    const map::PassId id = store.beginPass(pass);
    store.appendExperience(fixtureExperience(map::SubmapId{1}, id));
    store.recordUse(map::SubmapId{1}, id, true);
    store.finishPass(id, {3.0, 0.75});
  }
  rewrite(file, version, page_size);
}

void readEverything(const map::MapStore& store) {
  store.metadata();
  store.fileBytes();
  store.submapCount();
  store.edges();
  store.listPasses();
  store.listExperiences();
  for (const map::SubmapInfo& info : store.listSubmaps()) {
    store.loadSubmap(info.id);
    store.listExperiences(info.id);
    for (const map::SubmapExperience& e : store.loadExperiences(info.id))
      store.loadExperience(info.id, e.pass);
  }
}

}  // namespace vtr::fuzz
