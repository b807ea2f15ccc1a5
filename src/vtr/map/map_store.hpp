#pragma once
// One route's map on disk: an SQLite file (schema and version policy in
// docs/map-format.md). The teach pass creates it and writes each submap as it
// is finished, one transaction per submap (WAL, synchronous=FULL), so after a
// kill at any moment the file opens and holds every submap whose write
// returned, and no partial one. The repeat pass opens it read-only and reads
// submaps with loadSubmap() only, one at a time.
//
// Threads: one MapStore may be used from several threads at once. Every call that
// touches the SQLite connection (writeSubmap, finish, loadSubmap, listSubmaps, edges,
// submapCount) takes the store's mutex, so such calls run one after another: a call
// on the main thread waits while another thread's loadSubmap() is reading (the repeat
// pipeline loads the next submap on a std::async thread). file(), fileBytes() and
// metadata() take no lock; metadata() is fixed once open() returns, but on a teach
// store finish() updates it, so do not read metadata() while finish() runs. Do not
// move or destroy a MapStore while another thread is inside one of its calls.
//
// Opening checks that the file is ours (application_id), of our format version
// (user_version), not truncated and not corrupt (quick_check); loadSubmap()
// checks every row it reads. Every problem throws MapStoreError naming the
// file and the problem.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "vtr/map/map_metadata.hpp"
#include "vtr/map/map_store_error.hpp"
#include "vtr/map/submap.hpp"

namespace vtr::map {

inline constexpr std::int32_t kMapApplicationId = 0x76747231;  // "vtr1"
inline constexpr int kMapFormatVersion = 1;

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

class MapStore {
 public:
  /// Creates a new store for a teach pass. Refuses (MapStoreError) when `file`
  /// exists, unless `replace`; never replaces a file that is not a vtr map.
  static MapStore create(const std::filesystem::path& file, MapMetadata metadata,
                         bool replace = false);
  /// Opens an existing store read-only, after checking it.
  static MapStore open(const std::filesystem::path& file);

  ~MapStore();
  MapStore(MapStore&&) noexcept;
  MapStore& operator=(MapStore&&) noexcept;

  const std::filesystem::path& file() const;
  const MapMetadata& metadata() const;

  /// Writes the submap and its edges to submaps already stored, in one
  /// transaction. Throws for a duplicate id, a bad submap or a read-only store.
  void writeSubmap(const Submap& submap);
  /// Marks the teach pass complete and leaves a single file (journal_mode DELETE).
  void finish();

  /// Reads one submap with the edges touching it; throws for an unknown id or a corrupt row.
  Submap loadSubmap(SubmapId id) const;

  std::vector<SubmapInfo> listSubmaps() const;
  std::vector<SubmapEdge> edges() const;
  std::size_t submapCount() const;
  /// Size of the store on disk (file plus any WAL) in bytes.
  std::int64_t fileBytes() const;

 private:
  struct State;
  explicit MapStore(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace vtr::map
