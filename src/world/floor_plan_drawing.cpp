#include "meander/world/floor_plan_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meander/world/floor_plan_builder.hpp"

namespace meander::world {
namespace {

constexpr io::Rgb kFloor{255, 255, 255}, kWall{60, 60, 60}, kUnknown{222, 222, 222};
constexpr io::Rgb kDock{210, 30, 30}, kText{20, 20, 20};

io::Rgb Lerp(io::Rgb a, io::Rgb b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto m = [t](uint8_t x, uint8_t y) { return static_cast<uint8_t>(std::lround(x + (y - x) * t)); };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

// Solid from (near) the floor: tan for low pieces to dark brown at 2.2 m.
io::Rgb SolidColour(double z_max) { return Lerp({235, 200, 150}, {110, 60, 25}, z_max / 2.2); }
// Only above the robot: light to mid blue with height.
io::Rgb OverheadColour(double z_min) { return Lerp({205, 225, 245}, {140, 175, 220}, (z_min - 0.3) / 1.5); }

io::Rgb CellColour(const FloorPlan& plan, size_t cell, double robot_height) {
  switch (plan.cells[cell]) {
    case CellClass::kOccupied: return kWall;
    case CellClass::kUnknown: return kUnknown;
    case CellClass::kFree: break;
  }
  const auto spans = plan.Spans(cell);
  if (spans.empty()) return kFloor;
  double blocking_top = -1.0, lowest = 1e9;
  for (const Span& s : spans) {
    lowest = std::min<double>(lowest, s.z_min);
    if (s.z_min < robot_height) blocking_top = std::max<double>(blocking_top, s.z_max);
  }
  return blocking_top >= 0.0 ? SolidColour(blocking_top) : OverheadColour(lowest);
}

}  // namespace

double PlanPixelsPerMetre(const FloorPlan& plan, const PlanDrawOptions& o) {
  if (o.px_per_metre > 0.0) return o.px_per_metre;
  const double ppm = std::clamp(1.0 / plan.grid.resolution, 20.0, 100.0);
  // Small maps are enlarged to about 400 px across, so that a one-room map is still legible.
  const double side = std::max(plan.grid.width, plan.grid.height) * plan.grid.resolution;
  return side * ppm < 400.0 ? std::min(200.0, 400.0 / side) : ppm;
}

io::Canvas DrawFloorPlan(const FloorPlan& plan, const PlanDrawOptions& o) {
  const GridGeometry& g = plan.grid;
  const double ppm = PlanPixelsPerMetre(plan, o);
  const double legend_h = o.legend ? 70.0 / ppm : 0.0;
  // With a legend the picture is at least 600 px wide, so that the text fits beside a narrow room.
  const double x_max = std::max(g.x_max() + o.margin, g.origin_x - o.margin + (o.legend ? 600.0 / ppm : 0.0));
  io::Canvas canvas(g.origin_x - o.margin, g.origin_y - o.margin - legend_h, x_max, g.y_max() + o.margin, ppm,
                    {245, 245, 245});
  // Cells: sample the cell under each pixel centre (exact at one pixel per cell).
  const Eigen::Vector2d p0 = canvas.ToPixel({g.origin_x, g.y_max()});
  const Eigen::Vector2d p1 = canvas.ToPixel({g.x_max(), g.origin_y});
  const int c0 = std::max(0, static_cast<int>(std::floor(p0.x()))), c1 = std::min(canvas.width(), static_cast<int>(std::ceil(p1.x())));
  const int r0 = std::max(0, static_cast<int>(std::floor(p0.y()))), r1 = std::min(canvas.height(), static_cast<int>(std::ceil(p1.y())));
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) {
      const double x = g.origin_x + (c + 0.5 - p0.x()) / ppm;
      const double y = g.y_max() - (r + 0.5 - p0.y()) / ppm;
      int col = 0, row = 0;
      if (g.CellOf(x, y, &col, &row)) canvas.SetPixel(c, r, CellColour(plan, g.Index(col, row), o.robot_height));
    }
  }
  // Outlines of the furniture as authored, so adjacent pieces and table tops read as objects.
  for (const FurniturePiece& p : plan.furniture) {
    std::vector<Eigen::Vector2d> ring = p.polygon;
    if (ring.size() < 2) continue;
    ring.push_back(ring.front());
    const io::Rgb edge = p.z_min < o.robot_height ? io::Rgb{90, 50, 20} : io::Rgb{90, 120, 170};
    canvas.Polyline(ring, edge, 1);
  }
  if (plan.dock) {
    canvas.Circle(plan.dock->position(), o.robot_radius, kDock, 2);
    canvas.Arrow(plan.dock->position(), plan.dock->theta, o.robot_radius * 1.6, kDock, 2);
  }
  if (o.legend) {
    const int base = canvas.height() - 12;
    // Scale bar: 1 m.
    const int bar = static_cast<int>(std::lround(ppm));
    for (int dx = 0; dx < bar; ++dx)
      for (int dy = 0; dy < 4; ++dy) canvas.SetPixel(10 + dx, base - 40 + dy, kText);
    canvas.TextPx(10, base - 46, "1 m", kText, 0.4);
    char title[256];
    std::snprintf(title, sizeof(title), "%s  grid %.1f m x %.1f m  floor %.1f m^2  walls %.2f m", plan.name.c_str(),
                  g.width * g.resolution, g.height * g.resolution,
                  double(CountFreeCells(plan)) * g.resolution * g.resolution, plan.wall_height);
    canvas.TextPx(10, base - 20, title, kText, 0.4);
    struct Item {
      io::Rgb c;
      const char* label;
    };
    const Item items[] = {{kWall, "wall"},
                          {SolidColour(0.5), "furniture (darker = higher)"},
                          {OverheadColour(0.7), "top the robot passes under"},
                          {kDock, "dock"}};
    int x = 10;
    for (const Item& it : items) {
      for (int dx = 0; dx < 10; ++dx)
        for (int dy = 0; dy < 10; ++dy) canvas.SetPixel(x + dx, base - 8 + dy, it.c);
      canvas.TextPx(x + 14, base + 1, it.label, kText, 0.35);
      x += 14 + static_cast<int>(std::string(it.label).size()) * 7 + 12;
    }
  }
  return canvas;
}

}  // namespace meander::world
