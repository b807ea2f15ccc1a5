#include "demo_experiences.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "vtr/eval/repeat_summary_text.hpp"
#include "vtr/map/route_catalog.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/report/repeat_report.hpp"
#include "vtr/sim/appearance_series.hpp"

namespace vtr::cli {
namespace {

namespace fs = std::filesystem;

eval::RepeatSummary runPass(const sim::WorldSpec& world, const passes::SimTeachResult& teach,
                            const fs::path& map, const fs::path& out, const std::string& name,
                            const sim::AppearanceConfig& appearance, runtime::Config config,
                            const ExperienceDemoOptions& opt, report::RepeatReport& report) {
  passes::SimRepeatOptions o;
  o.name = name;
  o.map = map;
  o.appearance = appearance;
  o.rate = opt.rate;
  o.changes = "drift " + name;
  o.start_lateral = opt.start_lateral;
  o.start_heading_deg = opt.start_heading_deg;
  config.repeat.route.max_unlocalized_distance = opt.max_vo_distance;
  o.config = config;
  o.log_csv = out / ("repeat_" + name + ".csv");
  eval::RepeatSummary summary;
  try {
    observers::RepeatResult res = passes::repeatInSim(world, teach.gt, o);
    report.repeats.push_back(res.track);
    summary = res.summary;
  } catch (const navigation::RepeatRefused& e) {
    summary.name = name;
    summary.outcome = std::string("refused: ") + e.what();
  }
  report.summaries.push_back(summary);
  report::writeRepeatReport(out, report);
  return summary;
}

std::string cell(const eval::RepeatSummary& s) {
  char text[96];
  std::snprintf(text, sizeof text, "%s | %.1f | %.2f | %.3f | %.1f", s.completed ? "yes" : "**no**",
                s.localized_percent, s.longest_dropout_m, s.lateral.rms, s.median_ms);
  return text;
}

void writeTables(const fs::path& out, const std::vector<ExperienceDemoRow>& rows) {
  std::ofstream md(out / "experiences.md");
  md << experienceTable(rows);
  std::ofstream csv(out / "experiences.csv");
  csv << "pass,with_completed,with_localized_percent,with_longest_dropout_m,with_lateral_rms_m,"
         "with_median_ms,without_completed,without_localized_percent,without_longest_dropout_m,"
         "without_lateral_rms_m,without_median_ms,map_bytes,experiences,stored\n";
  for (const ExperienceDemoRow& r : rows)
    csv << r.pass << ',' << r.with.completed << ',' << r.with.localized_percent << ','
        << r.with.longest_dropout_m << ',' << r.with.lateral.rms << ',' << r.with.median_ms << ','
        << r.without.completed << ',' << r.without.localized_percent << ','
        << r.without.longest_dropout_m << ',' << r.without.lateral.rms << ',' << r.without.median_ms
        << ',' << r.map_bytes << ',' << r.experiences << ',' << r.stored << '\n';
  if (!md || !csv)
    throw std::runtime_error("cannot write the experience tables in " + out.string());
}

}  // namespace

std::string experienceTable(const std::vector<ExperienceDemoRow>& rows) {
  std::string t =
      "| pass | with: completed | loc % | longest dropout m | lateral RMS m | median ms | "
      "without: completed | loc % | longest dropout m | lateral RMS m | median ms | map MB | "
      "experiences |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ExperienceDemoRow& r : rows) {
    char tail[64];
    std::snprintf(tail, sizeof tail, " | %.2f | %zu |\n", r.map_bytes / 1e6, r.experiences);
    t += "| " + std::to_string(r.pass) + " | " + cell(r.with) + " | " + cell(r.without) + tail;
  }
  return t;
}

std::vector<ExperienceDemoRow> runExperienceDemo(const sim::WorldSpec& world,
                                                 const std::string& world_name,
                                                 const passes::SimTeachResult& teach,
                                                 const fs::path& out, const runtime::Config& config,
                                                 const ExperienceDemoOptions& opt) {
  const std::vector<sim::AppearanceConfig> series =
      sim::driftSeries(world, {.passes = opt.passes, .seed = opt.seed});
  const fs::path with_dir = out / "with", without_dir = out / "without";
  fs::create_directories(with_dir);
  fs::create_directories(without_dir);
  const fs::path with_map = with_dir / "route.vtrmap", without_map = without_dir / "route.vtrmap";
  fs::copy_file(teach.summary.store, with_map, fs::copy_options::overwrite_existing);
  fs::copy_file(teach.summary.store, without_map, fs::copy_options::overwrite_existing);
  runtime::Config with_config = config, without_config = config;
  with_config.repeat.experiences.record = true;
  without_config.repeat.experiences.record = false;
  without_config.repeat.experiences.select = 0;
  report::RepeatReport with_report, without_report;
  for (report::RepeatReport* r : {&with_report, &without_report}) {
    r->world = world_name;
    r->teach = teach.track;
  }
  with_report.title = "vtr demo: " + world_name + ", drifting appearance, with experiences";
  without_report.title = "vtr demo: " + world_name + ", drifting appearance, teach only";
  std::vector<ExperienceDemoRow> rows;
  for (int k = 1; k <= opt.passes; ++k) {
    ExperienceDemoRow row;
    row.pass = k;
    const std::string name = "drift-" + std::to_string(k);
    std::cout << "demo: pass " << k << " of " << opt.passes << " with experiences" << std::endl;
    row.with = runPass(world, teach, with_map, with_dir, name, series[static_cast<std::size_t>(k)],
                       with_config, opt, with_report);
    std::cout << "demo: pass " << k << " of " << opt.passes << " with the teach alone" << std::endl;
    row.without = runPass(world, teach, without_map, without_dir, name,
                          series[static_cast<std::size_t>(k)], without_config, opt, without_report);
    {
      const map::RouteInfo route = map::describeRoute(with_map);
      if (!route.error.empty()) throw std::runtime_error(route.error);
      row.map_bytes = route.bytes;
      row.experiences = route.experiences;
      row.stored = route.passes.back().experiences;
    }
    rows.push_back(row);
    std::cout << eval::summaryTable({row.with, row.without})
              << "map with experiences: " << row.map_bytes / 1e6 << " MB, " << row.experiences
              << " experiences (" << row.stored << " from this pass)\n"
              << std::flush;
    writeTables(out, rows);
  }
  std::cout << "\n"
            << experienceTable(rows) << "report: " << (out / "experiences.md").string() << ", "
            << (with_dir / "index.html").string() << ", " << (without_dir / "index.html").string()
            << "\n";
  int incomplete = 0;
  for (const ExperienceDemoRow& r : rows) incomplete += !r.with.completed;
  if (incomplete > 0)
    throw std::runtime_error(std::to_string(incomplete) + " of " + std::to_string(rows.size()) +
                             " passes with experiences did not complete (see the table above)");
  return rows;
}

}  // namespace vtr::cli
