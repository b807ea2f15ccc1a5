#include "vtr/report/repeat_report.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "vtr/eval/repeat_summary_text.hpp"
#include "vtr/plot/axes.hpp"
#include "vtr/plot/page.hpp"
#include "vtr/report/long_run_figures.hpp"
#include "vtr/serialize/json.hpp"

namespace vtr::report {
namespace {

using eval::PassTrack;
using eval::RepeatSummary;
using plot::Axes;
using plot::Colour;
using plot::paddedRange;
using plot::seriesColour;

const Colour kDropout{0.85, 0.1, 0.1, 0.9};
const Colour kDetour{0.2, 0.7, 0.3, 0.25};
const Colour kObstacleStop{0.85, 0.0, 0.6};
const Colour kTurnBack{0.1, 0.1, 0.1};

struct Span {
  double from_m = 0.0, to_m = 0.0;
};

/// The stretches of a repeat driven on a detour, in m driven.
std::vector<Span> detourSpans(const PassTrack& p) {
  std::vector<Span> spans;
  for (std::size_t k = 0; k < p.detouring.size() && k < p.distance.size(); ++k) {
    if (!p.detouring[k]) continue;
    if (k == 0 || !p.detouring[k - 1]) spans.push_back({p.distance[k], p.distance[k]});
    spans.back().to_m = p.distance[k];
  }
  return spans;
}

/// Shades a repeat's detours and draws a line at each of its obstacle stops and turn backs,
/// from y0 to y1 of the axes (under the error curves).
void markEvents(Axes& ax, const PassTrack& p, double y0, double y1) {
  for (const Span& s : detourSpans(p)) ax.rect(s.from_m, y0, s.to_m, y1, kDetour);
  for (double d : p.obstacle_stops_m) ax.polyline({d, d}, {y0, y1}, kObstacleStop, 2.0);
  for (double d : p.turn_backs_m) ax.polyline({d, d}, {y0, y1}, kTurnBack, 2.0);
}

/// The legend entries of the marks some repeat has.
void eventLegend(const std::vector<PassTrack>& repeats, std::vector<std::string>& names,
                 std::vector<Colour>& colours) {
  bool detour = false, stop = false, back = false;
  for (const PassTrack& p : repeats) {
    detour = detour || !detourSpans(p).empty();
    stop = stop || !p.obstacle_stops_m.empty();
    back = back || !p.turn_backs_m.empty();
  }
  if (detour) names.push_back("detour"), colours.push_back(kDetour);
  if (stop) names.push_back("obstacle stop"), colours.push_back(kObstacleStop);
  if (back) names.push_back("turn back"), colours.push_back(kTurnBack);
}

std::vector<double> concat(const std::vector<double>& a,
                           const std::vector<std::vector<double>>& rest) {
  std::vector<double> out = a;
  for (const auto& r : rest) out.insert(out.end(), r.begin(), r.end());
  return out;
}

void corridorFigure(const std::filesystem::path& file, const RepeatReport& r) {
  plot::Page page(1600, 800);
  std::vector<std::vector<double>> xs, ys;
  for (const PassTrack& p : r.repeats) xs.push_back(p.x), ys.push_back(p.y);
  const auto [x0, x1] = paddedRange(concat(r.teach.x, xs));
  const auto [y0, y1] = paddedRange(concat(r.teach.y, ys));
  Axes ax(page, 70, 40, 1500, 700, x0 - 3, x1 + 3, y0 - 3, y1 + 3, true);
  ax.band(r.teach.x, r.teach.y, 4.0, {0.85, 0.85, 0.85});
  ax.polyline(r.teach.x, r.teach.y, {0, 0, 0}, 1.0);
  std::vector<std::string> names{"teach +-2 m"};
  std::vector<Colour> colours{{0.6, 0.6, 0.6}};
  for (std::size_t i = 0; i < r.repeats.size(); ++i) {
    const PassTrack& p = r.repeats[i];
    ax.polyline(p.x, p.y, seriesColour(i), 1.2);
    std::vector<double> dx, dy;
    for (std::size_t k = 0; k < p.localized.size(); ++k)
      if (!p.localized[k]) dx.push_back(p.x[k]), dy.push_back(p.y[k]);
    ax.dots(dx, dy, 2.5, kDropout);
    names.push_back(p.name);
    colours.push_back(seriesColour(i));
  }
  names.push_back("not localized");
  colours.push_back(kDropout);
  ax.frame("Teach corridor (teach track +-2 m) with the repeat tracks, ground truth", "x (m)",
           "y (m)");
  ax.legend(names, colours);
  page.writePng(file.string());
}

void pitchRollFigure(const std::filesystem::path& file, const PassTrack& teach) {
  plot::Page page(1400, 420);
  const auto [y0, y1] = paddedRange(concat(teach.pitch_deg, {teach.roll_deg}));
  const double len = teach.distance.empty() ? 1.0 : teach.distance.back();
  Axes ax(page, 70, 40, 1300, 320, 0, len, std::min(-5.0, y0), std::max(5.0, y1));
  ax.hline(0, {0.6, 0.6, 0.6});
  ax.polyline(teach.distance, teach.pitch_deg, seriesColour(0));
  ax.polyline(teach.distance, teach.roll_deg, seriesColour(1));
  ax.frame("Vehicle pitch and roll along the route (teach pass, ground truth)", "distance (m)",
           "deg");
  ax.legend({"pitch", "roll"}, {seriesColour(0), seriesColour(1)});
  page.writePng(file.string());
}

void errorFigure(const std::filesystem::path& file, const RepeatReport& r) {
  plot::Page page(1400, 760);
  std::vector<std::vector<double>> lat, head;
  double len = 1.0;
  for (const PassTrack& p : r.repeats) {
    lat.push_back(p.lateral), head.push_back(p.heading_deg);
    if (!p.distance.empty()) len = std::max(len, p.distance.back());
  }
  auto [l0, l1] = paddedRange(concat({}, lat));
  auto [h0, h1] = paddedRange(concat({}, head));
  l0 = std::min(l0, -0.2), l1 = std::max(l1, 0.2), h0 = std::min(h0, -5.0), h1 = std::max(h1, 5.0);
  Axes top(page, 70, 40, 1300, 300, 0, len, l0, l1);
  Axes bottom(page, 70, 420, 1300, 300, 0, len, h0, h1);
  for (const PassTrack& p : r.repeats) markEvents(top, p, l0, l1), markEvents(bottom, p, h0, h1);
  std::vector<std::string> names;
  std::vector<Colour> colours;
  for (std::size_t i = 0; i < r.repeats.size(); ++i) {
    top.polyline(r.repeats[i].distance, r.repeats[i].lateral, seriesColour(i), 1.0);
    bottom.polyline(r.repeats[i].distance, r.repeats[i].heading_deg, seriesColour(i), 1.0);
    names.push_back(r.repeats[i].name);
    colours.push_back(seriesColour(i));
  }
  top.hline(0.1, {0.8, 0.3, 0.3}, 0.8);
  top.hline(-0.1, {0.8, 0.3, 0.3}, 0.8);
  top.frame("Lateral error to the teach track (ground truth); red: +-0.10 m", "distance driven (m)",
            "m");
  bottom.frame("Heading error to the teach track (ground truth)", "distance driven (m)", "deg");
  eventLegend(r.repeats, names, colours);
  top.legend(names, colours);
  page.writePng(file.string());
}

void costFigure(const std::filesystem::path& file, const RepeatReport& r) {
  plot::Page page(1000, 480);
  double top = 10.0;
  for (const PassTrack& p : r.repeats) {
    double sum = 0;
    for (const auto& [name, ms] : p.stage_mean_ms) sum += ms;
    top = std::max(top, sum * 1.15);
  }
  Axes ax(page, 70, 40, 700, 380, -0.5, double(r.repeats.size()) - 0.5, 0, top);
  std::vector<std::string> names;
  std::vector<Colour> colours;
  for (std::size_t i = 0; i < r.repeats.size(); ++i) {
    double base = 0;
    const auto& stages = r.repeats[i].stage_mean_ms;
    for (std::size_t k = 0; k < stages.size(); ++k) {
      ax.rect(double(i) - 0.35, base, double(i) + 0.35, base + stages[k].second, seriesColour(k));
      base += stages[k].second;
      if (i == 0) names.push_back(stages[k].first), colours.push_back(seriesColour(k));
    }
    page.text(ax.u(double(i)) - 30, 40 + 380 + 44, r.repeats[i].name, 10);
  }
  ax.frame("Processing cost per frame by stage (mean), per repeat", "", "ms per frame", false);
  ax.legend(names, colours);
  page.writePng(file.string());
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

std::string fixed(double x, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::string htmlTable(const std::vector<RepeatSummary>& summaries) {
  std::string h =
      "<table><tr><th>repeat</th><th>outcome</th><th>distance m</th><th>lateral RMS m</th>"
      "<th>p95 m</th><th>max m</th><th>heading RMS deg</th><th>localized %</th>"
      "<th>longest dropout m</th><th>median ms/frame</th><th>p95 ms</th><th>handoffs</th>"
      "<th>handoff waits</th><th>wall s</th><th>obstacle stops</th><th>detours</th>"
      "<th>collisions</th><th>closest approach m</th></tr>\n";
  char row[1024];
  for (const RepeatSummary& s : summaries) {
    std::snprintf(
        row, sizeof(row),
        "<tr><td>%s</td><td "
        "class=\"%s\">%s</td><td>%.1f</td><td>%.3f</td><td>%.3f</td><td>%.3f</td>"
        "<td>%.2f</td><td>%.1f</td><td>%.2f</td><td>%.1f</td><td>%.1f</td><td>%zu</td><td>%zu</td>"
        "<td>%.0f</td><td>%zu</td><td>%zu</td><td class=\"%s\">%zu</td><td>%s</td></tr>\n",
        s.name.c_str(), s.completed ? "ok" : "bad", s.outcome.c_str(), s.distance_m, s.lateral.rms,
        s.lateral.p95, s.lateral.max, s.heading_deg.rms, s.localized_percent, s.longest_dropout_m,
        s.median_ms, s.p95_ms, s.handoffs, s.handoff_waits, s.wall_s, s.obstacle_stops, s.detours,
        s.collisions > 0 ? "bad" : "", s.collisions,
        s.closest_approach_m ? fixed(*s.closest_approach_m, 2).c_str() : "-");
    h += row;
  }
  return h + "</table>\n";
}

/// Where each repeat drove a detour, stopped for an obstacle or turned back, as a list under
/// the error figure ("" when none did).
std::string eventsHtml(const std::vector<PassTrack>& repeats) {
  std::string items;
  for (const PassTrack& p : repeats) {
    std::string what;
    const auto add = [&what](const std::string& text) {
      what += (what.empty() ? "" : "; ") + text;
    };
    for (const Span& s : detourSpans(p))
      add("detour " + fixed(s.from_m, 1) + "-" + fixed(s.to_m, 1) + " m");
    for (double d : p.obstacle_stops_m) add("obstacle stop at " + fixed(d, 1) + " m");
    for (double d : p.turn_backs_m) add("turned back at " + fixed(d, 1) + " m");
    if (!what.empty()) items += "<li>" + p.name + ": " + what + "</li>";
  }
  if (items.empty()) return "";
  return "<p>Along the distance driven: shaded green, driven on a detour around an obstacle; "
         "magenta line, stopped for an obstacle; black line, turned back (the repeat back "
         "drives on from there).</p><ul>" +
         items + "</ul>\n";
}

/// The long run's figures and their section of index.html ("" when it has none).
std::string longRunSection(const std::filesystem::path& dir, const RepeatReport& r) {
  std::string html;
  if (r.reconstruction) {
    reconstructionFigure(dir / "reconstruction.png", *r.reconstruction);
    char line[256];
    std::snprintf(line, sizeof line,
                  "<p>Final error of the chained teach reconstruction: %.2f m (%.2f %% of "
                  "%.0f m), height %+.2f m; the repeat uses one submap at a time and never "
                  "this chain.</p>\n",
                  r.reconstruction->final_error_m, r.reconstruction->final_error_percent,
                  r.reconstruction->length_m, r.reconstruction->final_height_error_m);
    html += "<h2>Global reconstruction against ground truth (paper Fig. 6)</h2>" +
            std::string(line) + "<img src=\"reconstruction.png\">\n";
  }
  if (!r.profiles.empty()) {
    memoryFigure(dir / "memory.png", r.profiles);
    profileFigure(dir / "profile.png", r.profiles);
    html +=
        "<h2>Resident memory against distance</h2><img src=\"memory.png\">\n"
        "<h2>Cost, submaps and handoff waits against distance</h2><img src=\"profile.png\">\n";
  }
  return html;
}

}  // namespace

void writeRepeatReport(const std::filesystem::path& dir, const RepeatReport& r) {
  std::filesystem::create_directories(dir);
  corridorFigure(dir / "corridor.png", r);
  pitchRollFigure(dir / "pitch_roll.png", r.teach);
  errorFigure(dir / "errors.png", r);
  costFigure(dir / "cost.png", r);
  const std::string long_run = longRunSection(dir, r);
  writeText(dir / "summary.json",
            serialize::summaryJson(r.summaries, r.wall_s, r.profiles, r.reconstruction));
  std::string html =
      "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>" + r.title +
      "</title><style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
      "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}.ok{color:#070}"
      ".bad{color:#b00}img{max-width:100%}</style></head><body>\n<h1>" +
      r.title + "</h1>\n<p>World: " + r.world +
      ". Errors are measured in ground truth: signed distance from the repeat vehicle "
      "to the teach pass's true track.</p>\n" +
      htmlTable(r.summaries) + "<pre>" + r.notes +
      "</pre>\n<h2>Teach corridor (paper Fig. 9)</h2><img src=\"corridor.png\">\n"
      "<h2>Pitch and roll (paper Fig. 8)</h2><img src=\"pitch_roll.png\">\n"
      "<h2>Tracking errors</h2><img src=\"errors.png\">\n" +
      eventsHtml(r.repeats) + "<h2>Cost per frame</h2><img src=\"cost.png\">\n" + long_run +
      "<p>Files: summary.json, teach_gt.tum and repeat_*_gt.tum (TUM: t x y z qx qy qz qw, "
      "vehicle frame in the world), repeat_*.csv (per-frame logs).</p></body></html>\n";
  writeText(dir / "index.html", html);
}

}  // namespace vtr::report
