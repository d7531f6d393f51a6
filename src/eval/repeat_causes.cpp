#include "meander/eval/repeat_causes.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "meander/eval/plan_overlay.hpp"

namespace meander::eval {
namespace {

constexpr io::Rgb kOnce{222, 238, 222};
constexpr io::Rgb kCauseColour[kRepeatCauses] = {
    {255, 255, 255},  // none (unused)
    {90, 110, 230},   // transit
    {170, 60, 200},   // sweeps
    {225, 40, 40},    // parts
    {245, 165, 20},   // part_and_edge
    {20, 160, 150},   // within_part
    {95, 135, 25},    // edge_pass (olive: not the furniture's brown)
};
constexpr const char* kCauseText[kRepeatCauses] = {
    "",
    "transit: only the transits make it repeated",
    "sweeps: a sweep went over it again",
    "parts: two or more parts overlap",
    "part and edge pass: a part over the wall band",
    "within a part: its own lane ends, retraces",
    "edge pass: the passes along the walls alone",
};

}  // namespace

const char* ToString(RepeatCause cause) {
  switch (cause) {
    case RepeatCause::kNone: return "none";
    case RepeatCause::kTransit: return "transit";
    case RepeatCause::kSweeps: return "sweeps";
    case RepeatCause::kParts: return "parts";
    case RepeatCause::kPartAndEdge: return "part_and_edge";
    case RepeatCause::kWithinPart: return "within_part";
    case RepeatCause::kEdgePass: return "edge_pass";
  }
  return "?";
}

RepeatBreakdown AttributeRepeats(const CleanableFloor& floor, const occupancy::PortCoverage& cleaned,
                                 const std::vector<PathStretch>& path, double port_width) {
  // One sweep per owner: each part by its id, the other motions by their stretch code.
  std::map<int, occupancy::PortCoverage> by_owner;
  for (const PathStretch& s : path) {
    auto it = by_owner.try_emplace(s.part, floor.geometry, port_width).first;
    it->second.Break();  // an owner's stretches are not joined across the motions between them
    for (const Pose2& p : s.poses) it->second.AddPose(p);
  }
  RepeatBreakdown out;
  const size_t n = floor.cleanable.size();
  out.cause.assign(n, uint8_t(RepeatCause::kNone));
  const double cell_m2 = floor.geometry.resolution * floor.geometry.resolution;
  const auto& total = cleaned.passes();
  for (size_t i = 0; i < n && i < total.size(); ++i) {
    if (!floor.cleanable[i] || total[i] < 2) continue;
    int parts = 0, others = 0;
    bool sweep = false, edge = false, part_repeats = false;
    for (const auto& [owner, swept] : by_owner) {
      const int k = swept.passes()[i];
      if (k == 0 || owner == kTransitStretch) continue;
      others += k;
      if (owner >= 0) {
        ++parts;
        part_repeats = part_repeats || k >= 2;
      } else if (owner == kSweepStretch) {
        sweep = true;
      } else {
        edge = true;
      }
    }
    RepeatCause c = RepeatCause::kEdgePass;
    if (others < 2) c = RepeatCause::kTransit;
    else if (sweep) c = RepeatCause::kSweeps;
    else if (parts >= 2) c = RepeatCause::kParts;
    else if (parts == 1 && edge) c = RepeatCause::kPartAndEdge;
    else if (part_repeats) c = RepeatCause::kWithinPart;
    out.cause[i] = uint8_t(c);
    out.m2[size_t(c)] += cell_m2;
    out.repeated_m2 += cell_m2;
  }
  return out;
}

io::Canvas DrawRepeatCauses(const world::FloorPlan& plan, const CleanableFloor& floor,
                            const RepeatBreakdown& breakdown, const occupancy::PortCoverage& cleaned,
                            double cleaned_m2, const CoverageDrawOptions& o) {
  PlanCanvas pc = DrawPlanBackground(plan, o);
  io::Canvas& plan_canvas = pc.canvas;
  const auto& passes = cleaned.passes();
  ForEachCellPixel(plan_canvas, pc.ppm, floor.geometry, [&](int c, int r, size_t i) {
    if (!floor.cleanable[i] || passes[i] == 0) return;
    const uint8_t cause = breakdown.cause[i];
    plan_canvas.SetPixel(c, r, cause == uint8_t(RepeatCause::kNone) ? kOnce : kCauseColour[cause]);
  });

  // The plan with a legend below it: one row per cause with its area and share of the cleaned floor.
  const int row_h = 18, legend_h = 14 + row_h * int(kRepeatCauses);
  io::Canvas canvas(plan_canvas.width(), plan_canvas.height() + legend_h);
  for (int r = 0; r < plan_canvas.height(); ++r)
    for (int c = 0; c < plan_canvas.width(); ++c) canvas.SetPixel(c, r, plan_canvas.GetPixel(c, r));
  auto swatch = [&](int row_top, io::Rgb colour) {
    for (int r = row_top; r < row_top + 12; ++r)
      for (int c = 10; c < 22; ++c) canvas.SetPixel(c, r, colour);
  };
  const io::Rgb text{20, 20, 20};
  const double share_base = std::max(cleaned_m2, 1e-12);
  int top = plan_canvas.height() + 6;
  char buf[160];
  std::snprintf(buf, sizeof buf, "cleaned once (%.2f m^2)", std::max(0.0, cleaned_m2 - breakdown.repeated_m2));
  swatch(top, kOnce);
  canvas.TextPx(28, top + 11, buf, text, 0.4, 1);
  for (size_t k = 1; k < kRepeatCauses; ++k) {
    top += row_h;
    std::snprintf(buf, sizeof buf, "%s: %.2f m^2, %.1f %% of the cleaned floor", kCauseText[k], breakdown.m2[k],
                  100.0 * breakdown.m2[k] / share_base);
    swatch(top, kCauseColour[k]);
    canvas.TextPx(28, top + 11, buf, text, 0.4, 1);
  }
  if (!o.title.empty()) canvas.TextPx(8, 18, o.title, text, 0.5, 1);
  return canvas;
}

}  // namespace meander::eval
