#include <cstdio>
#include <sstream>

#include "vtr/calibration/rig_check.hpp"

namespace vtr::calibration {
namespace {

struct Finding {
  Verdict level;
  std::string text;
};

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char s[512];
  std::snprintf(s, sizeof(s), pattern, a, b, c);
  return s;
}

void rowFindings(const RigCheckReport& r, const RigCheckConfig& c, std::vector<Finding>* out) {
  if (r.median_abs_dy > c.poor_row_offset) {
    out->push_back({Verdict::kBad, format("Rows are off by %.2f px (median |dy|; signed %+.2f px): "
                                          "vtr matches along one row, so most stereo points are "
                                          "lost or wrong. Recalibrate.",
                                          r.median_abs_dy, r.median_dy)});
  } else if (r.median_abs_dy > c.good_row_offset) {
    out->push_back({Verdict::kMarginal,
                    format("Rows are off by %.2f px (median |dy|; signed %+.2f px, limit %.1f): "
                           "usable, but a recalibration would give more and better stereo points.",
                           r.median_abs_dy, r.median_dy, c.good_row_offset)});
  } else {
    out->push_back(
        {Verdict::kGood, format("Rows agree: median |dy| %.2f px (90 %% within %.2f px).",
                                r.median_abs_dy, r.p90_abs_dy)});
  }
  if (std::abs(r.dy_slope) > 0.3) {
    out->push_back({r.median_abs_dy > c.good_row_offset ? Verdict::kMarginal : Verdict::kGood,
                    format("The row error changes by %+.2f px per 100 px across the image: the "
                           "cameras are rolled against each other (or the calibration is).",
                           r.dy_slope)});
  }
}

void pointFindings(const RigCheckReport& r, const RigCheckConfig& c, std::vector<Finding>* out) {
  const double n = r.median_stereo_points;
  if (n < c.poor_stereo_points) {
    out->push_back({Verdict::kBad, format("Only %.0f stereo points per frame (median; need %.0f): "
                                          "too dark, too little texture, or left and right do not "
                                          "overlap.",
                                          n, c.poor_stereo_points)});
  } else if (n < c.good_stereo_points) {
    out->push_back({Verdict::kMarginal,
                    format("%.0f stereo points per frame (median; %.0f or more is comfortable).", n,
                           c.good_stereo_points)});
  } else {
    out->push_back({Verdict::kGood, format("%.0f stereo points per frame (median).", n)});
  }
}

void depthFindings(const RigCheckReport& r, const RigCheckConfig& c, std::vector<Finding>* out) {
  const double d = r.disparity_median;
  const std::string spread =
      format("disparities %.1f / %.1f / %.1f px (5th percentile / median / 95th)", r.disparity_p5,
             d, r.disparity_p95);
  const std::string depth = format("the median point is at %.1f m, known to +-%.2f m",
                                   r.depth_median, r.depth_precision_median);
  if (d < c.poor_median_disparity) {
    out->push_back({Verdict::kBad, "Scene too far for the baseline: " + spread + "; " + depth +
                                       ". Use a wider baseline or look at nearer ground."});
  } else if (d < c.good_median_disparity) {
    out->push_back({Verdict::kMarginal, "Small disparities: " + spread + "; " + depth + "."});
  } else {
    out->push_back({Verdict::kGood, "Depth: " + spread + "; " + depth + "."});
  }
}

}  // namespace

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::kGood:
      return "GOOD";
    case Verdict::kMarginal:
      return "MARGINAL";
    case Verdict::kBad:
      return "BAD";
  }
  return "?";
}

void judgeRigCheck(RigCheckReport* r, const RigCheckConfig& c) {
  std::vector<Finding> findings;
  if (r->row_matches < 20) {
    findings.push_back(
        {Verdict::kBad, "Only " + std::to_string(r->row_matches) +
                            " features matched between left and right over the checked frames: "
                            "black images, swapped cameras, or no overlap."});
  } else {
    rowFindings(*r, c, &findings);
  }
  pointFindings(*r, c, &findings);
  depthFindings(*r, c, &findings);
  std::stable_sort(findings.begin(), findings.end(), [](const Finding& a, const Finding& b) {
    return static_cast<int>(a.level) > static_cast<int>(b.level);
  });
  r->verdict = findings.front().level;
  r->findings.clear();
  for (const Finding& f : findings) r->findings.push_back(f.text);
}

std::string formatRigCheck(const RigCheckReport& r) {
  std::ostringstream os;
  os << "rig check of " << r.dataset << ": " << r.frames.size() << " frames, rig f "
     << format("%.1f px, baseline %.4f m, %.0fx", r.rig.fx, r.rig.baseline, r.rig.width)
     << r.rig.height << "\n";
  os << "frame  stereo points  row matches  median |dy| px\n";
  for (const FrameCheck& f : r.frames) {
    os << format("%5.0f  %13.0f  %11.0f", static_cast<double>(f.index),
                 static_cast<double>(f.stereo_points), static_cast<double>(f.row_matches))
       << format("  %14.2f\n", f.median_abs_dy);
  }
  os << format("row offset dy: median %+.3f px, median |dy| %.3f px, 90th percentile |dy| %.3f px",
               r.median_dy, r.median_abs_dy, r.p90_abs_dy)
     << " over " << r.row_matches << " matches\n";
  for (const std::string& f : r.findings) os << "  - " << f << "\n";
  const char* advice = r.verdict == Verdict::kGood ? "good enough for teach and repeat"
                       : r.verdict == Verdict::kMarginal
                           ? "usable for teach and repeat, with the caveats above"
                           : "not good enough for teach and repeat: fix the first point above";
  os << "verdict: " << toString(r.verdict) << ": " << advice << "\n";
  return os.str();
}

}  // namespace vtr::calibration
