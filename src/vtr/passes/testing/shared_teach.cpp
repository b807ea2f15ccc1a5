#include "vtr/passes/testing/shared_teach.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <system_error>

#include "vtr/passes/sim_passes.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::passes::testing {
namespace {

namespace fs = std::filesystem;

/// Holds an exclusive flock on `file` for its lifetime.
class FileLock {
 public:
  explicit FileLock(const fs::path& file) : fd_(::open(file.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0)
      throw std::runtime_error(file.string() + ": cannot lock the teach cache: " +
                               std::error_code(errno, std::generic_category()).message());
  }
  ~FileLock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

fs::path testBinary() { return fs::read_symlink("/proc/self/exe"); }

/// "<world>-<decimetres>-<binary mtime>": equal keys teach equal maps.
std::string cacheKey(const std::string& world, double length_m, const fs::path& binary) {
  const auto stamp =
      static_cast<std::uint64_t>(fs::last_write_time(binary).time_since_epoch().count());
  const std::string name = fs::path(world).stem().string();
  return name + "-" + std::to_string(std::lround(length_m * 10.0)) + "dm-" + std::to_string(stamp);
}

/// Removes entries of `world` and `length` taught by an earlier build of the binary.
void removeStale(const fs::path& dir, const std::string& key) {
  const std::string prefix = key.substr(0, key.rfind('-') + 1);
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name.rfind(key, 0) != 0 && e.path().extension() != ".lock")
      fs::remove(e.path());
  }
}

}  // namespace

SharedTeach::~SharedTeach() {
  if (!map.empty()) {
    std::error_code ignored;
    fs::remove(map, ignored);
  }
}

SharedTeach sharedTeach(const std::string& world, double length_m, const fs::path& map_copy) {
  const fs::path binary = testBinary();
  const fs::path dir = binary.parent_path() / "teach-cache";
  fs::create_directories(dir);
  const std::string key = cacheKey(world, length_m, binary);
  const fs::path cached_map = dir / (key + ".vtrmap");
  const fs::path cached_gt = dir / (key + ".gt.tum");  // written last: the entry is complete

  SharedTeach out;
  const FileLock lock(dir / (fs::path(world).stem().string() + ".lock"));
  if (!fs::exists(cached_gt)) {
    removeStale(dir, key);
    const fs::path tmp_map = dir / (key + ".tmp.vtrmap");
    SimTeachOptions o;
    o.max_length_m = length_m;
    o.progress = false;
    const SimTeachResult taught = teachInSim(sim::loadWorld(world), tmp_map, o);
    fs::rename(tmp_map, cached_map);
    const fs::path tmp_gt = dir / (key + ".tmp.tum");
    io::writeTrajectory(tmp_gt, taught.gt, io::TrajectoryFormat::kTum);
    fs::rename(tmp_gt, cached_gt);
    out.taught_here = true;
  }
  out.gt = io::readTrajectory(cached_gt, io::TrajectoryFormat::kTum);
  fs::copy_file(cached_map, map_copy, fs::copy_options::overwrite_existing);
  out.map = map_copy;
  return out;
}

}  // namespace vtr::passes::testing
