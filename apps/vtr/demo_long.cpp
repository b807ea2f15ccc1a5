#include "demo_long.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "vtr/eval/reconstruction.hpp"
#include "vtr/eval/repeat_summary_text.hpp"
#include "vtr/map/route_poses.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/observers/profile_observer.hpp"
#include "vtr/report/repeat_report.hpp"

namespace vtr::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Each chained submap pose with the true pose of the same teach frame (by timestamp).
std::vector<eval::ChainPair> pairWithTruth(const std::vector<map::ChainedSubmapPose>& chain,
                                           const std::vector<io::StampedPose>& gt) {
  constexpr double kStampTolerance = 1e-3;  // s; the stamps are the same frames' stamps
  std::vector<eval::ChainPair> pairs;
  for (const map::ChainedSubmapPose& pose : chain) {
    const auto after = std::lower_bound(gt.begin(), gt.end(), pose.timestamp,
                                        [](const io::StampedPose& p, double t) { return p.t < t; });
    auto nearest = after;
    if (after == gt.end() ||
        (after != gt.begin() && pose.timestamp - std::prev(after)->t < after->t - pose.timestamp))
      nearest = std::prev(after);
    if (nearest == gt.end() || std::abs(nearest->t - pose.timestamp) > kStampTolerance) continue;
    pairs.push_back({pose.T_v0_v, nearest->T});
  }
  return pairs;
}

/// The teach's submaps chained through their edges against its ground truth; nothing (and a
/// line saying why) for a route of fewer than two submaps with ground truth.
std::optional<eval::Reconstruction> teachReconstruction(const fs::path& map,
                                                        const std::vector<io::StampedPose>& gt) {
  const std::vector<eval::ChainPair> pairs =
      pairWithTruth(map::chainedSubmapPoses(map::MapStore::open(map)), gt);
  if (pairs.size() < 2) {
    std::cout << "demo: no reconstruction figure: " << pairs.size()
              << " submap(s) with ground truth\n";
    return std::nullopt;
  }
  return eval::compareReconstruction(pairs);
}

struct LongRepeat {
  std::optional<observers::RepeatResult> result;
  eval::PassProfile profile;
  std::string refused;  ///< why the repeat was refused (empty: it ran)
};

LongRepeat runRepeat(const sim::WorldSpec& world, const passes::SimTeachResult& teach,
                     const fs::path& out, const runtime::Config& config,
                     const LongDemoOptions& opt) {
  passes::SimRepeatOptions o;
  o.name = "plain-1";
  o.map = out / "teach.vtrmap";
  o.rate = opt.rate;
  o.start_lateral = opt.start_lateral;
  o.start_heading_deg = opt.start_heading_deg;
  o.config = config;
  o.log_csv = out / "repeat_plain-1.csv";
  auto profile = std::make_shared<observers::ProfileObserver>(
      o.name, observers::ProfileConfig{opt.profile_every_m});
  std::cout << "demo: repeat plain-1 at " << opt.rate << " Hz, "
            << config.repeat.tracker.nominal_speed << " m/s" << std::endl;
  LongRepeat r;
  try {
    r.result = passes::repeatInSim(world, teach.gt, o, {profile});
    io::writeTrajectory(out / "repeat_plain-1_gt.tum", r.result->gt, io::TrajectoryFormat::kTum);
  } catch (const navigation::RepeatRefused& e) {
    r.refused = e.what();
  }
  r.profile = profile->profile();
  return r;
}

std::string megabytes(const eval::PassProfile& p, double distance_m) {
  char text[64];
  const eval::ProfileSample s = sampleNear(p, distance_m);
  std::snprintf(text, sizeof text, "%.1f MB at %.0f m", s.rss_mb, s.distance_m);
  return text;
}

/// The figures the issue bounds, one line each.
std::string figuresText(const report::RepeatReport& report, double teach_wall_s,
                        double repeat_wall_s) {
  std::string text;
  char line[320];
  for (const eval::PassProfile& p : report.profiles) {
    if (p.samples.empty()) continue;
    const eval::ProfileSample& end = p.samples.back();
    const double at200 = sampleNear(p, 200.0).rss_mb;
    std::snprintf(line, sizeof line,
                  "%s: resident memory %s, %s (end %+.1f %% of 200 m); %zu submaps, %zu "
                  "handoff waits\n",
                  p.name.c_str(), megabytes(p, 200.0).c_str(), megabytes(p, end.distance_m).c_str(),
                  at200 > 0 ? 100.0 * (end.rss_mb / at200 - 1.0) : 0.0, end.submaps,
                  end.handoff_waits);
    text += line;
  }
  if (report.reconstruction) {
    std::snprintf(line, sizeof line,
                  "teach reconstruction (submaps chained through their edges): final error "
                  "%.2f m (%.2f %% of %.0f m), height %+.2f m\n",
                  report.reconstruction->final_error_m, report.reconstruction->final_error_percent,
                  report.reconstruction->length_m, report.reconstruction->final_height_error_m);
    text += line;
  }
  std::snprintf(line, sizeof line, "long run wall time %.0f s (teach %.0f s, repeat %.0f s)\n",
                report.wall_s, teach_wall_s, repeat_wall_s);
  return text + line;
}

}  // namespace

eval::ProfileSample sampleNear(const eval::PassProfile& profile, double distance_m) {
  const auto nearest = std::min_element(
      profile.samples.begin(), profile.samples.end(),
      [distance_m](const eval::ProfileSample& a, const eval::ProfileSample& b) {
        return std::abs(a.distance_m - distance_m) < std::abs(b.distance_m - distance_m);
      });
  return nearest == profile.samples.end() ? eval::ProfileSample{} : *nearest;
}

void runLongDemo(const sim::WorldSpec& world, const passes::SimTeachResult& teach,
                 const eval::PassProfile& teach_profile, const fs::path& out,
                 const runtime::Config& config, const LongDemoOptions& opt) {
  const auto start = Clock::now();
  report::RepeatReport report;
  report.title = "vtr demo --long: " + opt.world_name;
  report.world = opt.world_name;
  report.teach = teach.track;
  report.reconstruction = teachReconstruction(out / "teach.vtrmap", teach.gt);
  if (!teach_profile.samples.empty()) report.profiles.push_back(teach_profile);
  const LongRepeat repeat = runRepeat(world, teach, out, config, opt);
  if (repeat.result) {
    report.repeats.push_back(repeat.result->track);
    report.summaries.push_back(repeat.result->summary);
  } else {
    report.summaries.push_back({});
    report.summaries.back().name = "plain-1";
    report.summaries.back().outcome = "refused: " + repeat.refused;
  }
  report.profiles.push_back(repeat.profile);
  report.wall_s = opt.wall_start_s + std::chrono::duration<double>(Clock::now() - start).count();
  const std::string figures = figuresText(report, teach.wall_s, report.summaries.back().wall_s);
  report.notes = navigation::formatTeachSummary(teach.summary) + figures;
  report::writeRepeatReport(out, report);
  std::cout << eval::summaryTable(report.summaries) << figures
            << "report: " << (out / "index.html").string() << "\n";
  if (!report.summaries.back().completed)
    throw std::runtime_error("the long repeat did not complete (see the table above)");
}

}  // namespace vtr::cli
