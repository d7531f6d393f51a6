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
  const occupancy::GridGeometry& g = floor.geometry;
  const size_t n = g.size();
  // Each owner (a part by its id, the sweeps, the edge pass) is swept alone, its stretches not
  // joined across the motions between them, and folded into three counts per cell before the
  // next one is swept: a run has hundreds of parts, and one sweep of the grid each at once would
  // not fit a large plan. The transits need no sweep: only what the others leave matters.
  std::vector<uint16_t> others(n, 0);  // passes of all owners but the transits (saturating)
  std::vector<uint8_t> parts(n, 0);    // parts that pass the cell (saturating)
  std::vector<uint8_t> flags(n, 0);    // kSweepPasses | kEdgePasses | kPartRepeats
  constexpr uint8_t kSweepPasses = 1, kEdgePasses = 2, kPartRepeats = 4;
  std::map<int, std::vector<const PathStretch*>> by_owner;
  for (const PathStretch& s : path)
    if (s.part != kTransitStretch) by_owner[s.part].push_back(&s);
  const double reach = 0.5 * port_width + g.resolution;
  for (const auto& [owner, stretches] : by_owner) {
    occupancy::PortCoverage swept(g, port_width);
    double x0 = g.x_max(), y0 = g.y_max(), x1 = g.origin_x, y1 = g.origin_y;
    for (const PathStretch* s : stretches) {
      swept.Break();
      for (const Pose2& p : s->poses) {
        swept.AddPose(p);
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
      }
    }
    // Only the cells the owner's port can have reached.
    int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
    g.CellOf(x0 - reach, y0 - reach, &c0, &r0);
    g.CellOf(x1 + reach, y1 + reach, &c1, &r1);
    const uint8_t flag = owner >= 0 ? 0 : owner == kSweepStretch ? kSweepPasses : kEdgePasses;
    for (int r = std::max(r0, 0); r <= std::min(r1, g.height - 1); ++r)
      for (int c = std::max(c0, 0); c <= std::min(c1, g.width - 1); ++c) {
        const size_t i = g.Index(c, r);
        const int k = swept.passes()[i];
        if (k == 0) continue;
        others[i] = uint16_t(std::min(65535, others[i] + k));
        flags[i] |= flag;
        if (owner >= 0) {
          parts[i] = uint8_t(std::min(255, parts[i] + 1));
          if (k >= 2) flags[i] |= kPartRepeats;
        }
      }
  }
  RepeatBreakdown out;
  out.cause.assign(n, uint8_t(RepeatCause::kNone));
  const double cell_m2 = g.cell_area();
  const auto& total = cleaned.passes();
  for (size_t i = 0; i < n; ++i) {
    if (!floor.cleanable[i] || total[i] < 2) continue;
    RepeatCause c = RepeatCause::kEdgePass;
    if (others[i] < 2) c = RepeatCause::kTransit;
    else if (flags[i] & kSweepPasses) c = RepeatCause::kSweeps;
    else if (parts[i] >= 2) c = RepeatCause::kParts;
    else if (parts[i] == 1 && (flags[i] & kEdgePasses)) c = RepeatCause::kPartAndEdge;
    else if (flags[i] & kPartRepeats) c = RepeatCause::kWithinPart;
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
