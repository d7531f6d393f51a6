#include "meander/eval/motion_breakdown.hpp"

#include <algorithm>
#include <cstdio>

#include "meander/occupancy/port_coverage.hpp"

namespace meander::eval {
namespace {

int MotionIndex(int stretch_part) {
  if (stretch_part >= 0) return 0;
  if (stretch_part == kTransitStretch) return 1;
  if (stretch_part == kSweepStretch) return 2;
  return 3;  // kEdgeStretch
}

io::Rgb MotionColour(size_t k) {
  static const io::Rgb colours[] = {{60, 160, 80}, {130, 130, 130}, {230, 150, 40}, {60, 110, 200}};
  return colours[std::min<size_t>(k, 3)];
}

io::Rgb Darker(io::Rgb c) { return {uint8_t(c.r * 0.5), uint8_t(c.g * 0.5), uint8_t(c.b * 0.5)}; }

std::string Format(const char* fmt, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

std::vector<MotionShare> CoverageByMotion(const CleanableFloor& floor, const std::vector<PathStretch>& path,
                                          double port_width) {
  std::vector<MotionShare> out = {{"parts"}, {"transit"}, {"sweeps"}, {"edge_pass"}};
  for (size_t k = 0; k < out.size(); ++k) {
    occupancy::PortCoverage swept(floor.geometry, port_width);
    for (const PathStretch& s : path) {
      if (MotionIndex(s.part) != int(k)) continue;
      // Stretches of one motion are not joined across the motions between them.
      swept.Break();
      for (size_t i = 0; i < s.poses.size(); ++i) {
        swept.AddPose(s.poses[i]);
        if (i > 0) out[k].length_m += s.poses[i].DistanceTo(s.poses[i - 1]);
      }
    }
    const CoverageReport rep = EvaluateCoverage(floor, swept);
    out[k].cleaned_m2 = rep.cleaned_m2;
    out[k].repeated = rep.repeated;
  }
  return out;
}

CoverageReport CoverageWithoutTransit(const CleanableFloor& floor, const std::vector<PathStretch>& path,
                                      double port_width) {
  occupancy::PortCoverage swept(floor.geometry, port_width);
  for (const PathStretch& s : path) {
    // A transit between two motions separates their passes (the port is off on the way).
    swept.Break();
    if (MotionIndex(s.part) == MotionIndex(kTransitStretch)) continue;
    for (const Pose2& p : s.poses) swept.AddPose(p);
  }
  return EvaluateCoverage(floor, swept);
}

io::Canvas DrawMotionBreakdown(const std::vector<MotionShare>& by_motion,
                               const std::map<std::string, double>& transit_by_purpose_m, double cleanable_m2,
                               const std::string& title) {
  const int width = 960, label = 110, bar_max = 560, row_h = 30;
  const int rows = int(by_motion.size());
  const int height = 70 + 2 * (rows * row_h + 40) + 50;
  io::Canvas canvas(width, height);
  // Pixel rectangle with row 0 at the top (the canvas' world y points up).
  auto rect = [&](int c0, int r0, int c1, int r1, io::Rgb c) {
    if (c1 <= c0) return;  // a bar of no length is not drawn
    canvas.FillRect({double(c0), double(height - r1)}, {double(c1), double(height - r0)}, c);
  };
  const io::Rgb black{0, 0, 0}, grey{110, 110, 110};
  canvas.TextPx(12, 24, title, black, 0.5, 1);

  // The path driven, by motion; the transit split by purpose.
  int top = 60;
  canvas.TextPx(12, top, "path driven [m]", black, 0.45, 1);
  top += 12;
  double longest = 1e-9;
  for (const MotionShare& m : by_motion) longest = std::max(longest, m.length_m);
  static const io::Rgb purpose_colours[] = {{90, 90, 90},    {170, 170, 170}, {200, 80, 80}, {140, 90, 170},
                                            {80, 160, 170},  {210, 190, 60},  {40, 40, 40},  {220, 130, 180}};
  for (int k = 0; k < rows; ++k) {
    const MotionShare& m = by_motion[size_t(k)];
    const int r0 = top + k * row_h, r1 = r0 + row_h - 8;
    canvas.TextPx(12, r1 - 6, m.motion, black, 0.4, 1);
    const int full = int(bar_max * m.length_m / longest);
    if (m.motion == "transit" && !transit_by_purpose_m.empty()) {
      double done = 0.0;
      size_t j = 0;
      for (const auto& [purpose, length] : transit_by_purpose_m) {
        const int c0 = label + int(full * done / std::max(m.length_m, 1e-9));
        done += length;
        const int c1 = label + int(full * done / std::max(m.length_m, 1e-9));
        rect(c0, r0, c1, r1, purpose_colours[j++ % 8]);
      }
    } else {
      rect(label, r0, label + full, r1, MotionColour(size_t(k)));
    }
    canvas.TextPx(label + full + 8, r1 - 6, Format("%.1f m", m.length_m), black, 0.4, 1);
  }
  // Legend of the transit's purposes.
  top += rows * row_h + 4;
  int col = label;
  size_t j = 0;
  for (const auto& [purpose, length] : transit_by_purpose_m) {
    const std::string text = purpose + " " + Format("%.0f m", length);
    if (col + 14 + 9 * int(text.size()) > width - 10) {
      col = label;
      top += 18;
    }
    rect(col, top, col + 12, top + 12, purpose_colours[j++ % 8]);
    canvas.TextPx(col + 16, top + 11, text, grey, 0.38, 1);
    col += 16 + 9 * int(text.size()) + 14;
  }

  // The floor each motion alone swept, the repeated share darker, against the cleanable floor.
  top += 44;
  canvas.TextPx(12, top, "floor each motion alone swept [m^2] (darker: swept in two or more passes)", black, 0.45, 1);
  top += 12;
  double widest = std::max(cleanable_m2, 1e-9);
  for (const MotionShare& m : by_motion) widest = std::max(widest, m.cleaned_m2);
  const double scale = bar_max / widest;
  const int at = label + int(scale * cleanable_m2);  // the cleanable floor: a line at 100 %
  for (int k = 0; k < rows; ++k) {
    const MotionShare& m = by_motion[size_t(k)];
    const int r0 = top + k * row_h, r1 = r0 + row_h - 8;
    canvas.TextPx(12, r1 - 6, m.motion, black, 0.4, 1);
    const int full = int(scale * m.cleaned_m2), rep = int(scale * m.cleaned_m2 * m.repeated);
    rect(label, r0, label + full, r1, MotionColour(size_t(k)));
    rect(label, r0, label + rep, r1, Darker(MotionColour(size_t(k))));
    canvas.TextPx(std::max(label + full, at) + 8, r1 - 6,
                  Format("%.1f m^2, %.0f %% repeated", m.cleaned_m2, 100.0 * m.repeated), black, 0.4, 1);
  }
  rect(at, top - 4, at + 2, top + rows * row_h, black);
  canvas.TextPx(std::min(at + 4, width - 200), top + rows * row_h + 16, Format("cleanable %.1f m^2", cleanable_m2),
                black, 0.4, 1);
  return canvas;
}

}  // namespace meander::eval
