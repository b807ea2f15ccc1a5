// Cost and yield of localizing against the teach plus K stored experiences (issue 10), on
// rendered images: for every submap of a route (every --every-th), its first reference pose
// is rendered in the simulator at the teach's ground-truth pose under an appearance (a pass
// of the drift series, or none), the frame's features are extracted, and the frame is
// localized against the submap with the experience selector set to select 0, 1, 2, 4 and 8
// stored experiences, from the taught pose as prior. Prints, per K: frames, localized %,
// median inliers (and of them from experiences), median and p95 ms of selection plus
// localization.
//
//   vtr_bench_experience_localization --map ROUTE --teach-gt GT.tum [--world paper-route]
//       [--drift-pass K --drift-passes N --drift-seed S] [--every N]
// e.g. after `vtr demo --experiences 8 --out D`:
//   vtr_bench_experience_localization --map D/with/route.vtrmap --teach-gt D/teach_gt.tum
//       --drift-pass 8
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "vtr/io/trajectory_io.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/navigation/experience_selector.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/sim/appearance_series.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/world_file.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace {

using namespace vtr;

struct Options {
  std::string map, teach_gt, world = "paper-route";
  int drift_pass = 0, drift_passes = 8, every = 1;
  std::uint64_t drift_seed = 1;
};

constexpr int kRepeats = 3;

struct Tally {
  std::size_t frames = 0, localized = 0;
  std::vector<double> ms, select_ms, inliers, from_experiences, stored;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

/// The ground-truth pose nearest in time to `t`.
const io::StampedPose& nearest(const std::vector<io::StampedPose>& gt, double t) {
  auto it = std::lower_bound(gt.begin(), gt.end(), t,
                             [](const io::StampedPose& p, double s) { return p.t < s; });
  if (it == gt.end()) return gt.back();
  if (it != gt.begin() && t - (it - 1)->t < it->t - t) --it;
  return *it;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--map")
      o.map = v;
    else if (k == "--teach-gt")
      o.teach_gt = v;
    else if (k == "--world")
      o.world = v;
    else if (k == "--drift-pass")
      o.drift_pass = std::stoi(v);
    else if (k == "--drift-passes")
      o.drift_passes = std::stoi(v);
    else if (k == "--drift-seed")
      o.drift_seed = std::stoull(v);
    else if (k == "--every")
      o.every = std::max(1, std::stoi(v));
    else
      throw std::invalid_argument("unknown option " + k);
  }
  if (o.map.empty() || o.teach_gt.empty())
    throw std::invalid_argument("--map and --teach-gt are required");
  return o;
}

}  // namespace

int main(int argc, char** argv) try {
  const Options o = parse(argc, argv);
  const map::MapStore store = map::MapStore::open(o.map);
  const std::vector<io::StampedPose> gt =
      io::readTrajectory(o.teach_gt, io::TrajectoryFormat::kTum);
  if (gt.empty()) throw std::invalid_argument(o.teach_gt + " holds no poses");
  const sim::WorldSpec world = sim::loadWorld(o.world);
  sim::SimulatorConfig sc;
  if (o.drift_pass > 0)
    sc.appearance =
        sim::driftPass(world, o.drift_pass, {.passes = o.drift_passes, .seed = o.drift_seed});
  sim::Simulator simulator(world, sc);
  const camera::StereoRig rig = simulator.camera().rig;
  vision::StereoExtractor extractor(rig, navigation::FrontEndConfig{}.extractor);
  const localization::SubmapLocalizer base(rig);
  const std::vector<int> selects{0, 1, 2, 4, 8};
  std::vector<Tally> tallies(selects.size());
  const geometry::Transform T_v_c = store.metadata().T_v_c;
  const std::vector<map::SubmapInfo> submaps = store.listSubmaps();
  for (std::size_t i = 0; i < submaps.size(); i += static_cast<std::size_t>(o.every)) {
    auto teach = std::make_shared<const map::Submap>(store.loadSubmap(submaps[i].id));
    std::vector<std::shared_ptr<const map::SubmapExperience>> stored;
    for (map::SubmapExperience& e : store.loadExperiences(teach->id))
      stored.push_back(std::make_shared<const map::SubmapExperience>(std::move(e)));
    const geometry::Transform& T_w_v = nearest(gt, teach->reference.front().timestamp).T;
    const geometry::Vec3 x = T_w_v.linear().col(0);
    simulator.place(T_w_v.translation().x(), T_w_v.translation().y(), std::atan2(x.y(), x.x()));
    const sim::StepResult r = simulator.render();
    const vision::StereoFrame frame = extractor.extract(r.pair.left, r.pair.right, r.pair.stamp);
    const geometry::Transform prior = teach->T_m_v(0) * T_v_c;
    // Two rounds, the first unmeasured: the renderer's threads may still be busy after
    // render() returns, which made whichever K ran first look slow.
    for (std::size_t n = 0; n < 2 * selects.size(); ++n) {
      const std::size_t k = n % selects.size();
      const bool measured = n >= selects.size();
      navigation::ExperienceConfig ec;
      ec.select = selects[k];
      navigation::ExperienceSelector selector(ec);
      localization::SubmapLocalizer localizer = base;
      localization::LocalizationResult loc;
      // The fastest of kRepeats: the machine's other load is not the cost.
      double ms = 1e9, select_ms = 1e9;
      for (int rep = 0; rep < kRepeats; ++rep) {
        const auto start = std::chrono::steady_clock::now();
        selector.setSubmap(teach, stored);
        localizer.setSubmap(selector.select(frame));
        const auto selected = std::chrono::steady_clock::now();
        loc = localizer.localize(frame, prior, false);
        selector.observe(loc);
        const auto end = std::chrono::steady_clock::now();
        ms = std::min(ms, std::chrono::duration<double, std::milli>(end - start).count());
        select_ms = std::min(select_ms,
                             std::chrono::duration<double, std::milli>(selected - start).count());
      }
      if (!measured) continue;
      if (!loc.localized)
        std::fprintf(stderr, "\nsubmap %lld, select %d: not localized (%s)\n",
                     static_cast<long long>(teach->id.value), selects[k], loc.reason.c_str());
      Tally& t = tallies[k];
      ++t.frames;
      t.localized += loc.localized;
      t.ms.push_back(ms);
      t.select_ms.push_back(select_ms);
      t.inliers.push_back(loc.inliers);
      int from = 0;
      for (const auto& [pass, n] : selector.lastInliers())
        if (pass != map::kTeachPass) from += n;
      t.from_experiences.push_back(from);
      t.stored.push_back(static_cast<double>(stored.size()));
    }
    std::fprintf(stderr, "\rsubmap %zu of %zu", i + 1, submaps.size());
  }
  std::fprintf(stderr, "\n");
  std::printf("%-8s %7s %11s %13s %16s %10s %9s\n", "select", "frames", "localized%", "inliers p50",
              "from exp. p50", "ms p50", "ms p95");
  for (std::size_t k = 0; k < selects.size(); ++k) {
    const Tally& t = tallies[k];
    std::printf("%-8d %7zu %11.1f %13.0f %16.0f %10.2f %9.2f %15.2f\n", selects[k], t.frames,
                100.0 * t.localized / std::max<std::size_t>(1, t.frames), quantile(t.inliers, 0.5),
                quantile(t.from_experiences, 0.5), quantile(t.ms, 0.5), quantile(t.ms, 0.95),
                quantile(t.select_ms, 0.5));
  }
  std::printf(
      "map %s: %zu submaps, median %.0f stored experiences per submap; world %s, drift "
      "pass %d of %d (seed %llu); prior = the taught pose\n",
      o.map.c_str(), submaps.size(), quantile(tallies[0].stored, 0.5), o.world.c_str(),
      o.drift_pass, o.drift_passes, static_cast<unsigned long long>(o.drift_seed));
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "vtr_bench_experience_localization: %s\n", e.what());
  return 1;
}
