// What a change of appearance does to feature matching (issue 10): the same places of a
// world's route rendered under the teach appearance and under a change, features extracted
// by the front end in both, and for every teach feature whose 3D point reprojects within
// 1.5 px (and 1 px of disparity) of a repeat feature: how often the detector found it again
// (repeatable), the Hamming distance of the two descriptors, and whether the localizer's
// descriptor test (max_distance, ratio) would take the pair among the repeat features in
// its search radius.
//
//   vtr_bench_appearance_matching [--world NAME] [--changes LIST] [--seed S] [--every M]
//                                 [--lateral M] [--heading DEG] [--features orb|orb-upright]
//                                 [--conditioning on|off]
// --conditioning off: the front end without image_conditioning.hpp, for a side-by-side.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "vtr/localization/landmark_matcher.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/world_file.hpp"
#include "vtr/vision/hamming.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Options {
  std::string world = "paper-route";
  std::string changes = "lighting";
  std::uint64_t seed = 3;
  double every = 5.0;
  double lateral = 0.0, heading_deg = 0.0;
};

vtr::vision::StereoExtractorConfig g_extractor = vtr::navigation::FrontEndConfig{}.extractor;

struct Tally {
  std::size_t teach = 0, repeat = 0, repeatable = 0, passes = 0, unique = 0;
  std::vector<int> hamming;
};

vtr::vision::StereoFrame extract(vtr::sim::Simulator& sim, const vtr::camera::StereoRig& rig,
                                 double x, double y, double yaw, vtr::geometry::Transform& T_w_c) {
  sim.place(x, y, yaw);
  const vtr::sim::StepResult r = sim.render();
  T_w_c = r.T_w_c;
  vtr::vision::StereoExtractor extractor(rig, g_extractor);
  return extractor.extract(r.pair.left, r.pair.right, r.pair.stamp);
}

void compare(const vtr::vision::StereoFrame& a, const vtr::vision::StereoFrame& b,
             const vtr::geometry::Transform& T_b_a, const vtr::camera::StereoRig& rig, Tally& t) {
  const vtr::localization::LandmarkMatchConfig match;
  t.teach += a.size();
  t.repeat += b.size();
  const int bytes = a.descriptors.cols;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const vtr::geometry::Vec3 p_b = T_b_a * a.features[i].p_c;
    if (p_b.z() < 0.5) continue;
    const vtr::camera::StereoObservation o = vtr::camera::project(rig, p_b);
    int same = -1, best = 999, second = 999;
    double nearest = 1.5;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const auto& f = b.features[j].obs;
      const double du = f.u - o.u, dv = f.v - o.v, dist = std::hypot(du, dv);
      if (dist > match.search_radius_px) continue;
      const int h = vtr::vision::hammingDistance(a.descriptors.ptr<std::uint8_t>(i),
                                                 b.descriptors.ptr<std::uint8_t>(j), bytes);
      if (dist < nearest && std::abs(f.d - o.d) < 1.0) {
        nearest = dist;
        same = static_cast<int>(j);
      }
      if (h < best) {
        second = best;
        best = h;
      } else if (h < second) {
        second = h;
      }
    }
    if (same < 0) continue;
    ++t.repeatable;
    const int h = vtr::vision::hammingDistance(a.descriptors.ptr<std::uint8_t>(i),
                                               b.descriptors.ptr<std::uint8_t>(same), bytes);
    t.hamming.push_back(h);
    if (h <= match.max_distance) ++t.passes;
    if (h <= match.max_distance && h == best && best < match.ratio * second) ++t.unique;
  }
}

int percentile(std::vector<int> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--world")
      o.world = v;
    else if (k == "--changes")
      o.changes = v;
    else if (k == "--seed")
      o.seed = std::stoull(v);
    else if (k == "--every")
      o.every = std::stod(v);
    else if (k == "--lateral")
      o.lateral = std::stod(v);
    else if (k == "--heading")
      o.heading_deg = std::stod(v);
    else if (k == "--conditioning")
      g_extractor.conditioning.enabled = v != "off";
    else if (k == "--features")
      g_extractor.feature_type =
          v == "orb" ? vtr::vision::FeatureType::kOrb : vtr::vision::FeatureType::kOrbUpright;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const vtr::sim::WorldSpec world = vtr::sim::loadWorld(o.world);
  vtr::sim::Simulator teach(world, {});
  vtr::sim::SimulatorConfig changed;
  changed.appearance = vtr::sim::parseChanges(o.changes, o.seed);
  changed.seed = o.seed;
  vtr::sim::Simulator repeat(world, changed);
  const vtr::camera::StereoRig rig = teach.camera().rig;
  Tally all;
  std::printf("%-8s %7s %7s %8s %9s %8s %8s\n", "s m", "teach", "repeat", "repeat%", "ham p50",
              "pass%", "unique%");
  for (double s = 0.5; s < teach.route().length(); s += o.every) {
    const vtr::sim::RoutePoint p = teach.route().at(s);
    vtr::geometry::Transform T_w_a, T_w_b;
    const vtr::vision::StereoFrame a = extract(teach, rig, p.x, p.y, p.heading, T_w_a);
    const double yaw = p.heading + o.heading_deg * kDeg;
    const vtr::vision::StereoFrame b = extract(repeat, rig, p.x - std::sin(p.heading) * o.lateral,
                                               p.y + std::cos(p.heading) * o.lateral, yaw, T_w_b);
    Tally t;
    compare(a, b, T_w_b.inverse() * T_w_a, rig, t);
    const double n = std::max<std::size_t>(1, t.repeatable);
    std::printf("%-8.1f %7zu %7zu %8.1f %9d %8.1f %8.1f\n", s, t.teach, t.repeat,
                100.0 * t.repeatable / std::max<std::size_t>(1, t.teach),
                percentile(t.hamming, 0.5), 100.0 * t.passes / n, 100.0 * t.unique / n);
    all.teach += t.teach;
    all.repeat += t.repeat;
    all.repeatable += t.repeatable;
    all.passes += t.passes;
    all.unique += t.unique;
    all.hamming.insert(all.hamming.end(), t.hamming.begin(), t.hamming.end());
  }
  const double n = std::max<std::size_t>(1, all.repeatable);
  std::printf("%-8s %7zu %7zu %8.1f %9d %8.1f %8.1f\n", "all", all.teach, all.repeat,
              100.0 * all.repeatable / std::max<std::size_t>(1, all.teach),
              percentile(all.hamming, 0.5), 100.0 * all.passes / n, 100.0 * all.unique / n);
  std::printf(
      "world %s, changes %s (seed %llu), offset %.2f m %.1f deg, conditioning %s; repeat%% = "
      "teach "
      "features found again within 1.5 px; pass%% = of those within Hamming %d; "
      "unique%% = and best and ratio test in %0.f px\n",
      o.world.c_str(), o.changes.c_str(), static_cast<unsigned long long>(o.seed), o.lateral,
      o.heading_deg, g_extractor.conditioning.enabled ? "on" : "off",
      vtr::localization::LandmarkMatchConfig{}.max_distance,
      vtr::localization::LandmarkMatchConfig{}.search_radius_px);
  return 0;
}
