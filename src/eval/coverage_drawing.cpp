#include "meander/eval/coverage_drawing.hpp"

#include <algorithm>
#include <cmath>

#include "meander/eval/plan_overlay.hpp"
#include "meander/occupancy/ros_map_writer.hpp"
#include "meander/world/floor_plan_drawing.hpp"

namespace meander::eval {
namespace {

// a moved toward b by t (0: a, 1: b), channel by channel.
io::Rgb Blend(io::Rgb a, io::Rgb b, double t) {
  auto m = [t](uint8_t x, uint8_t y) { return uint8_t(std::lround(x + (y - x) * t)); };
  return io::Rgb{m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

constexpr io::Rgb kMissed{255, 120, 0};  // warning orange
// Cleaned: light to dark green by passes 1, 2, 3+.
constexpr io::Rgb kCleaned[3] = {{190, 235, 190}, {110, 195, 120}, {40, 130, 60}};

// The last true pose of a run's path, or null for an empty path.
const Pose2* LastPose(const std::vector<PathStretch>& path) {
  for (auto it = path.rbegin(); it != path.rend(); ++it)
    if (!it->poses.empty()) return &it->poses.back();
  return nullptr;
}

constexpr io::Rgb kEndTrue{20, 20, 20};
constexpr io::Rgb kEndEstimate{220, 0, 200};

void DrawBody(io::Canvas& canvas, const Pose2& pose, double radius, io::Rgb colour) {
  canvas.Circle(pose.position(), radius, colour, 2);
  canvas.Arrow(pose.position(), pose.theta, 0.25, colour, 2);
}

}  // namespace

PlanCanvas DrawPlanBackground(const world::FloorPlan& plan, const CoverageDrawOptions& o) {
  world::PlanDrawOptions po;
  po.px_per_metre = o.px_per_metre;
  po.robot_radius = o.robot_radius;
  po.robot_height = o.robot_height;
  io::Canvas canvas = world::DrawFloorPlan(plan, po);
  const double ppm = world::PlanPixelsPerMetre(plan, po);
  return {std::move(canvas), ppm};
}

io::Rgb PartColour(int part) {
  static constexpr io::Rgb kPalette[] = {{31, 119, 180}, {214, 39, 40},  {148, 103, 189}, {140, 86, 75},
                                         {227, 119, 194}, {23, 190, 207}, {188, 189, 34},  {255, 127, 14},
                                         {44, 60, 140},  {120, 20, 60}};
  const int n = int(sizeof kPalette / sizeof kPalette[0]);
  return kPalette[((part % n) + n) % n];
}

io::Canvas DrawCoverage(const world::FloorPlan& plan, const CleanableFloor& floor,
                        const occupancy::PortCoverage& cleaned, const std::vector<PathStretch>& path,
                        const CoverageDrawOptions& o) {
  PlanCanvas pc = DrawPlanBackground(plan, o);
  io::Canvas& canvas = pc.canvas;
  const auto& g = floor.geometry;
  const auto& passes = cleaned.passes();
  ForEachCellPixel(canvas, pc.ppm, g, [&](int c, int r, size_t i) {
    if (passes[i] > 0) {
      canvas.SetPixel(c, r, kCleaned[std::min<int>(passes[i], 3) - 1]);
    } else if (floor.cleanable[i]) {
      canvas.SetPixel(c, r, kMissed);
    }
  });
  for (const PathStretch& s : path) {
    std::vector<Eigen::Vector2d> pts;
    pts.reserve(s.poses.size());
    for (const Pose2& p : s.poses) pts.push_back(p.position());
    if (pts.size() < 2) continue;
    if (s.part == kTransitStretch) {
      canvas.Polyline(pts, {90, 90, 90}, 1, true);
    } else if (s.part == kSweepStretch) {
      canvas.Polyline(pts, {60, 20, 90}, 1);  // dark violet, solid: it cleans
    } else if (s.part == kEdgeStretch) {
      canvas.Polyline(pts, {0, 70, 110}, 1);  // dark teal, solid: it cleans
    } else {
      canvas.Polyline(pts, PartColour(s.part), 1);
    }
  }
  // Where the body ended: on the dock after a run that got home, elsewhere when it did not.
  if (const Pose2* end = LastPose(path)) {
    DrawBody(canvas, *end, o.robot_radius, kEndTrue);
    canvas.TextPx(8, 36, "black circle: the robot at the end of its path", kEndTrue, 0.4, 1);
  }
  if (!o.title.empty()) canvas.TextPx(8, 18, o.title, {20, 20, 20}, 0.5, 1);
  return std::move(pc.canvas);
}

io::Canvas DrawBelief(const world::FloorPlan& plan, const occupancy::OccupancyGrid2D& belief,
                      const std::vector<Pose2>& estimated_path, const std::vector<PathStretch>& true_path,
                      const CoverageDrawOptions& o) {
  PlanCanvas pc = DrawPlanBackground(plan, o);
  io::Canvas& canvas = pc.canvas;
  ForEachPixelOver(canvas, pc.ppm, belief.geometry, [&](int c, int r, double x, double y) {
    const occupancy::CellState st = belief.AtPoint({x, y});
    if (st == occupancy::CellState::kFree) {
      canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), {120, 170, 255}, 0.45));
    } else if (st == occupancy::CellState::kOccupied) {
      canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), {150, 0, 0}, 0.8));
    }
  });
  for (const PathStretch& s : true_path) {
    std::vector<Eigen::Vector2d> pts;
    for (const Pose2& p : s.poses) pts.push_back(p.position());
    if (pts.size() >= 2) canvas.Polyline(pts, {150, 150, 150}, 1);
  }
  std::vector<Eigen::Vector2d> est;
  for (const Pose2& p : estimated_path) est.push_back(p.position());
  if (est.size() >= 2) canvas.Polyline(est, {20, 60, 200}, 1);
  if (const Pose2* end = LastPose(true_path)) {
    DrawBody(canvas, *end, o.robot_radius, kEndTrue);
    if (!estimated_path.empty()) DrawBody(canvas, estimated_path.back(), o.robot_radius, kEndEstimate);
    canvas.TextPx(8, 36, "circles: the robot at the end (black) and where it believed it was (magenta)", kEndTrue, 0.4, 1);
  }
  if (!o.title.empty()) canvas.TextPx(8, 18, o.title, {20, 20, 20}, 0.5, 1);
  return std::move(pc.canvas);
}

io::Canvas DrawMapError(const world::FloorPlan& plan, const occupancy::OccupancyGrid2D& belief,
                        const MapErrorReport& report, const CoverageDrawOptions& o) {
  PlanCanvas pc = DrawPlanBackground(plan, o);
  io::Canvas& canvas = pc.canvas;
  const occupancy::GridGeometry pg = ToOccupancyGeometry(plan.grid);
  constexpr io::Rgb kFound{0, 170, 60}, kMissed{230, 30, 30}, kNear{30, 40, 160}, kFar{230, 0, 220};
  if (report.belief.size() == belief.geometry.size())
    ForEachPixelOver(canvas, pc.ppm, belief.geometry, [&](int c, int r, double x, double y) {
      int bc = 0, br = 0;
      belief.geometry.CellOf(x, y, &bc, &br);
      if (!belief.geometry.Contains(bc, br)) return;
      const uint8_t b = report.belief[belief.geometry.Index(bc, br)];
      if (b == 1) canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), kNear, 0.45));
      if (b == 2) canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), kFar, 0.9));
    });
  // The boundary on top, each cell at least 4 cm wide so that a one-cell line shows.
  if (report.boundary.size() == pg.size()) {
    const double half = 0.5 * std::max(pg.resolution, 0.04);
    for (size_t i = 0; i < pg.size(); ++i) {
      if (!report.boundary[i]) continue;
      const Eigen::Vector2d p = pg.CellCenter(i);
      canvas.FillRect(p - Eigen::Vector2d(half, half), p + Eigen::Vector2d(half, half),
                      report.boundary[i] == 1 ? kFound : kMissed);
    }
  }
  canvas.TextPx(8, 36, "boundary found green, missed red; robot's walls near blue, far magenta",
                {20, 20, 20}, 0.4, 1);
  if (!o.title.empty()) canvas.TextPx(8, 18, o.title, {20, 20, 20}, 0.5, 1);
  return std::move(pc.canvas);
}

io::Canvas DrawDecision(const world::FloorPlan& plan, const planner::DecisionSnapshot& d, int candidates_shown,
                        const CoverageDrawOptions& o) {
  PlanCanvas pc = DrawPlanBackground(plan, o);
  io::Canvas& canvas = pc.canvas;
  ForEachPixelOver(canvas, pc.ppm, d.belief->geometry, [&](int c, int r, double x, double y) {
    const occupancy::CellState st = d.belief->AtPoint({x, y});
    if (d.cleaned->PassesAt({x, y}) > 0) {
      canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), {60, 170, 60}, 0.45));
    } else if (st == occupancy::CellState::kFree) {
      canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), {120, 170, 255}, 0.45));
    }
    if (st == occupancy::CellState::kOccupied) canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), {150, 0, 0}, 0.8));
  });
  const int n = std::min<int>(candidates_shown, int(d.ranked->size()));
  for (int i = n - 1; i >= 0; --i) {
    const planner::RankedCandidate& rc = (*d.ranked)[size_t(i)];
    const bool chosen = d.chosen == &rc;
    const io::Rgb col = chosen ? io::Rgb{220, 0, 200} : io::Rgb{230, 140, 0};
    for (const auto& [a, b] : rc.candidate.predicted_lanes) canvas.Line(a, b, col, chosen ? 2 : 1);
    canvas.Arrow(rc.candidate.start.position(), rc.candidate.start.theta, 0.25, col, chosen ? 2 : 1);
  }
  if (d.path && d.path->size() >= 2) canvas.Polyline(*d.path, {220, 0, 200}, 1, true);
  canvas.Circle(d.estimate.position(), o.robot_radius, {20, 60, 200}, 2);
  canvas.Arrow(d.estimate.position(), d.estimate.theta, 0.25, {20, 60, 200}, 2);
  char buf[256];
  if (d.chosen) {
    std::snprintf(buf, sizeof buf, "decision %d at %.0f s: %zu ranked, chosen %s gain %.2f m^2, transit %.2f m",
                  d.index, d.time, d.ranked->size(), planner::ToString(d.chosen->candidate.border),
                  d.chosen->candidate.gain_m2, d.chosen->transit_estimate);
  } else {
    std::snprintf(buf, sizeof buf, "decision %d at %.0f s: %zu ranked, none chosen (%.2f m2 cleaned)", d.index, d.time, d.ranked->size(), d.cleaned->CleanedArea());
  }
  canvas.TextPx(8, 18, buf, {20, 20, 20}, 0.5, 1);
  return std::move(pc.canvas);
}

void WriteCoverageCountMap(const occupancy::PortCoverage& cleaned, const std::string& yaml_path) {
  std::vector<uint8_t> v(cleaned.passes().size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = uint8_t(std::min<int>(cleaned.passes()[i], 255));
  occupancy::WriteRosRawMap(cleaned.geometry(), v, yaml_path);
}

}  // namespace meander::eval

namespace meander::eval {

io::Canvas DrawCoveragePlan(const world::FloorPlan& plan, const planner::CoveragePlan& cp, const CoverageDrawOptions& o) {
  PlanCanvas pc = DrawPlanBackground(plan, o);
  io::Canvas& canvas = pc.canvas;
  ForEachPixelOver(canvas, pc.ppm, cp.geometry, [&](int c, int r, double x, double y) {
    int gc = 0, gr = 0;
    cp.geometry.CellOf(x, y, &gc, &gr);
    if (!cp.geometry.Contains(gc, gr)) return;
    const int room = cp.room_label[cp.geometry.Index(gc, gr)];
    if (room >= 0) canvas.SetPixel(c, r, Blend(canvas.GetPixel(c, r), PartColour(room * 7 + 3), 0.25));
  });
  const io::Rgb kTour{110, 110, 110}, kUnadjoined{220, 0, 0};
  Eigen::Vector2d last = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < cp.tour.size(); ++k) {
    const planner::PlannedStep& step = cp.tour[k];
    const auto lanes = planner::StepLanes(cp, step);
    if (lanes.empty()) continue;
    if (k > 0) canvas.DashedLine(last, lanes.front().first, kTour, 1);
    const io::Rgb colour = Blend(PartColour(int(step.cell)), {0, 0, 0}, 0.25);
    for (size_t i = 0; i < lanes.size(); ++i) {
      canvas.Line(lanes[i].first, lanes[i].second, i == 0 && !step.adjoins_map ? kUnadjoined : colour, 2);
      if (i + 1 < lanes.size()) canvas.Line(lanes[i].second, lanes[i + 1].first, colour, 1);
    }
    canvas.Circle(lanes.front().first, 0.04, colour, 1, true);
    const Eigen::Vector2d px = canvas.ToPixel(lanes.front().first);
    canvas.TextPx(int(px.x()) + 3, int(px.y()) - 3, std::to_string(k + 1), {20, 20, 20}, 0.3, 1);
    last = lanes.back().second;
  }
  if (!o.title.empty()) canvas.TextPx(8, 18, o.title, {20, 20, 20}, 0.5, 1);
  canvas.TextPx(8, 36, "rooms tinted; cells' lanes in colour, numbered in tour order; tour dashed; red: a first lane no map node borders",
                {20, 20, 20}, 0.35, 1);
  return std::move(pc.canvas);
}

}  // namespace meander::eval
