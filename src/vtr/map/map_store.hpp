#pragma once
// One route's map on disk: an SQLite file (schema and version policy in
// docs/map-format.md). The teach pass creates it and writes each submap as it
// is finished, one transaction per submap (WAL, synchronous=FULL), so after a
// kill at any moment the file opens and holds every submap whose write
// returned, and no partial one. The repeat pass opens it read-only, or with
// openForExperiences() to store what it saw (experience.hpp): beginPass(), one
// appendExperience() per submap driven through (one transaction each, as crash-safe
// as a teach write), finishPass(). It reads submaps with loadSubmap() only, one at a
// time, and their experiences with loadExperiences().
//
// Versions: a store of format version 1 (no passes, no experiences) opens read-only
// unchanged, with no experiences and the teach pass as listPasses(); openForExperiences()
// and upgrade() upgrade it in place to version 2 in one transaction.
//
// Threads: one MapStore may be used from several threads at once. Every call that
// touches the SQLite connection (writeSubmap, finish, loadSubmap, listSubmaps, edges,
// submapCount and every pass and experience call) takes the store's mutex, so such calls run one
// after another: a call on the main thread waits while another thread's loadSubmap() is reading
// (the repeat pipeline loads the next submap on a std::async thread). file(), fileBytes() and
// metadata() take no lock; metadata() is fixed once open() returns, but on a teach
// store finish() updates it, so do not read metadata() while finish() runs. Do not
// move or destroy a MapStore while another thread is inside one of its calls.
//
// Opening checks that the file is ours (application_id), of our format version
// (user_version) and whole and not corrupt as SQLite sees it, WAL included (quick_check:
// a store whose last checkpoint hit a full disk is shorter than its header says but
// whole with its WAL; without one it is refused as truncated); loadSubmap()
// checks every row it reads. Every problem throws MapStoreError naming the
// file and the problem.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vtr/map/experience.hpp"
#include "vtr/map/map_metadata.hpp"
#include "vtr/map/map_store_error.hpp"
#include "vtr/map/submap.hpp"

namespace vtr::map {

inline constexpr std::int32_t kMapApplicationId = 0x76747231;  // "vtr1"
inline constexpr int kMapFormatVersion = 2;

/// A submap's summary row, for listings (`vtr map info`); not a way to read it.
struct SubmapInfo {
  SubmapId id;
  double path_length_m = 0.0;
  std::int64_t pose_count = 0;
  std::int64_t landmark_count = 0;
  geometry::Vec3 plane_n = geometry::Vec3::UnitZ();
  double plane_b = 0.0;
  PlaneMethod plane_method = PlaneMethod::kWeightedLandmarks;
  std::int64_t plane_weighted = 0;  ///< landmarks with weight > 0 in the plane fit
  std::int64_t bytes = 0;           ///< sum of the row's BLOB sizes
};

/// What MapStore::upgrade() did.
struct StoreUpgrade {
  int from_version = 0;
  int to_version = 0;
  bool changed() const { return from_version != to_version; }
};

class MapStore {
 public:
  /// Creates a new store for a teach pass. Refuses (MapStoreError) metadata that open()
  /// would refuse (fromKeyValues), and `file` when it
  /// exists, unless `replace`; never replaces a file that is not a vtr map, nor one
  /// another process is writing (a teach, a repeat storing experiences: file_lock.hpp).
  /// Replacing, the new store is built beside the route (file() is FILE.replacing) and
  /// finish() swaps it in; a replacement that is never finished leaves the route as it was.
  static MapStore create(const std::filesystem::path& file, MapMetadata metadata,
                         bool replace = false);
  /// Opens an existing store read-only, after checking it. Never changes the file; a
  /// version-1 store opens as it is (no experiences).
  static MapStore open(const std::filesystem::path& file);
  /// Opens an existing store for a repeat pass that stores experiences: checked, writable,
  /// a version-1 store upgraded in place first (one transaction; a failure leaves it
  /// unchanged and throws). Opening and closing without beginPass() writes nothing more.
  static MapStore openForExperiences(const std::filesystem::path& file,
                                     const ExperienceStoreConfig& config = {});
  /// Upgrades `file` in place to kMapFormatVersion (no change when it already is).
  static StoreUpgrade upgrade(const std::filesystem::path& file);
  /// Makes `file` a single file again (its WAL checkpointed into it, journal mode DELETE);
  /// refused while another process writes it. Returns the bytes of WAL folded in.
  static std::int64_t checkpoint(const std::filesystem::path& file);
  /// Copies the store `from` (as SQLite sees it, WAL included) to the new single file `to`
  /// (refused when it exists, unless `replace`), built beside it and checked before it
  /// appears; `from` is not changed. The safe way to copy a map (a copy of FILE alone
  /// misses what is still in FILE-wal).
  static void copy(const std::filesystem::path& from, const std::filesystem::path& to,
                   bool replace = false);

  ~MapStore();
  MapStore(MapStore&&) noexcept;
  MapStore& operator=(MapStore&&) noexcept;

  /// The store's file (while a replacement is built: FILE.replacing beside the route).
  const std::filesystem::path& file() const;
  const MapMetadata& metadata() const;
  /// The format version of the file as opened (1 for an old store opened read-only).
  int formatVersion() const;
  /// Opened for writing (create, or openForExperiences): passes and experiences can be stored.
  bool writable() const;

  /// Writes the submap and its edges to submaps already stored, in one
  /// transaction. Throws for a duplicate id, a bad submap or a read-only store.
  void writeSubmap(const Submap& submap);
  /// Marks the teach pass complete (and pass 1 finished, with its length along the
  /// reference path) and leaves a single file (journal_mode DELETE). A replacement is then
  /// checked (quick_check) and renamed over the route it replaces (file() becomes the route);
  /// if either fails, the route stays as it was and MapStoreError says so.
  void finish();
  /// Empty when finish() left a single file; else why it could not (a full disk): the route
  /// is complete and whole in file() and file()-wal together, which must then be kept and
  /// copied together (copy() does) until checkpoint() succeeds.
  const std::string& checkpointProblem() const;
  /// The route this store replaces when finish() succeeds (create with replace of an
  /// existing route), else nothing.
  const std::optional<std::filesystem::path>& replaces() const;

  /// Reads one submap with the edges touching it; throws for an unknown id or a corrupt row.
  Submap loadSubmap(SubmapId id) const;

  std::vector<SubmapInfo> listSubmaps() const;
  std::vector<SubmapEdge> edges() const;
  std::size_t submapCount() const;
  /// The route's length along its reference paths, each submap's overlap with the next
  /// counted once (what finish() stores as the teach pass's length).
  double referenceLengthM() const;
  /// Size of the store on disk (file plus any WAL) in bytes.
  std::int64_t fileBytes() const;

  // Passes and experiences (experience.hpp). Writes need openForExperiences(); each is
  // its own transaction.

  /// Starts a repeat pass (kind must be kRepeat): stored at once, state running, the next
  /// pass id. Switches the file to WAL until finishPass() / abortPass().
  PassId beginPass(PassInfo pass);
  /// Stores one submap experience of a running pass, in one transaction: the row, then, if
  /// the submap now holds more than max_per_submap, the least useful others dropped
  /// (leastUseful(); never the teach, never this one). Throws for an unknown or
  /// not-running pass, an unknown submap, a duplicate (pass, submap), bad landmarks or
  /// another descriptor width.
  /// Returns the passes whose experience of this submap was dropped.
  std::vector<PassId> appendExperience(const SubmapExperience& experience);
  /// Marks a running pass finished with its summary; back to a single file.
  void finishPass(PassId pass, const PassSummary& summary);
  /// Marks a running pass aborted (its stored experiences stay) with the figures it reached;
  /// back to a single file.
  void abortPass(PassId pass, const std::string& reason, const PassSummary& summary = {});
  /// Every pass by id, the teach pass first (for a version-1 store: the teach pass only,
  /// made from the metadata).
  std::vector<PassInfo> listPasses() const;

  /// The stored experiences of `submap` (not the teach's, which is the submap), newest
  /// first; each row checked. Empty for a version-1 store.
  std::vector<SubmapExperience> loadExperiences(SubmapId submap) const;
  /// One stored experience; throws when there is none.
  SubmapExperience loadExperience(SubmapId submap, PassId pass) const;
  /// The experiences of `submap` without their landmarks, newest first (cheap).
  std::vector<ExperienceInfo> listExperiences(SubmapId submap) const;
  /// Every stored experience without landmarks, by submap, newest first within one.
  std::vector<ExperienceInfo> listExperiences() const;

  /// Counts uses of experiences by a localizer, one transaction for the batch (record a
  /// submap's uses at once, e.g. when leaving it, not one per frame). Uses of the teach
  /// pass and of experiences no longer stored are skipped; returns the uses counted.
  std::size_t recordUse(std::span<const ExperienceUse> uses);
  void recordUse(SubmapId submap, PassId experience, bool contributed);

 private:
  struct State;
  explicit MapStore(std::unique_ptr<State> state);
  void swapIn();
  void closePass(PassId pass, PassState state, const std::string& reason,
                 const PassSummary& summary);
  std::unique_ptr<State> state_;
};

}  // namespace vtr::map
