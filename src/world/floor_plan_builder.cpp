#include "meander/world/floor_plan_builder.hpp"

#include <algorithm>
#include <cmath>

#include "meander/world/furniture.hpp"

namespace meander::world {
namespace {

// Calls f(col, row) for every cell of the grid whose centre is inside the polygon (even-odd),
// by scanlines through the cell centres: exact and linear in the covered area.
template <class F>
void ForEachCellInPolygon(const GridGeometry& g, const std::vector<Eigen::Vector2d>& poly, F&& f) {
  if (poly.size() < 3 || g.width <= 0 || g.height <= 0) return;
  double y_lo = poly[0].y(), y_hi = poly[0].y();
  for (const auto& p : poly) {
    y_lo = std::min(y_lo, p.y());
    y_hi = std::max(y_hi, p.y());
  }
  const int row_lo = std::max(0, static_cast<int>(std::floor((y_lo - g.origin_y) / g.resolution - 0.5)));
  const int row_hi = std::min(g.height - 1, static_cast<int>(std::ceil((y_hi - g.origin_y) / g.resolution - 0.5)));
  std::vector<double> xs;
  for (int row = row_lo; row <= row_hi; ++row) {
    const double yc = g.origin_y + (row + 0.5) * g.resolution;
    xs.clear();
    for (size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
      // Half-open rule on y so a vertex on the scanline is counted once.
      if ((a.y() <= yc) != (b.y() <= yc)) xs.push_back(a.x() + (yc - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x lies in [xs[k], xs[k+1]).
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - g.origin_x) / g.resolution - 0.5)));
      const int c1 = std::min(g.width - 1, static_cast<int>(std::ceil((xs[k + 1] - g.origin_x) / g.resolution - 0.5)) - 1);
      for (int col = c0; col <= c1; ++col) f(col, row);
    }
  }
}

}  // namespace

bool PointInPolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() <= p.y()) != (b.y() <= p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

FloorPlan MakeEmptyPlan(const GridGeometry& grid, CellClass fill, double wall_height) {
  FloorPlan plan;
  plan.grid = grid;
  plan.cells.assign(grid.size(), fill);
  plan.wall_height = wall_height;
  RebuildSpans(plan);
  return plan;
}

FloorPlan MakeRectangleRoom(double width, double depth, double wall_height, double resolution,
                            double wall_thickness) {
  const int wall_cells = std::max(1, static_cast<int>(std::lround(wall_thickness / resolution)));
  const int in_w = std::max(1, static_cast<int>(std::lround(width / resolution)));
  const int in_h = std::max(1, static_cast<int>(std::lround(depth / resolution)));
  GridGeometry g;
  g.width = in_w + 2 * wall_cells;
  g.height = in_h + 2 * wall_cells;
  g.resolution = resolution;
  g.origin_x = -wall_cells * resolution;
  g.origin_y = -wall_cells * resolution;
  FloorPlan plan;
  plan.name = "rectangle_room";
  plan.source = "MakeRectangleRoom";
  plan.grid = g;
  plan.wall_height = wall_height;
  plan.cells.assign(g.size(), CellClass::kOccupied);
  for (int row = wall_cells; row < wall_cells + in_h; ++row)
    for (int col = wall_cells; col < wall_cells + in_w; ++col) plan.cells[g.Index(col, row)] = CellClass::kFree;
  RebuildSpans(plan);
  return plan;
}

void SetCellsInPolygon(FloorPlan& plan, const std::vector<Eigen::Vector2d>& polygon, CellClass value) {
  ForEachCellInPolygon(plan.grid, polygon, [&](int col, int row) { plan.cells[plan.grid.Index(col, row)] = value; });
}

void SetCellsInRect(FloorPlan& plan, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, CellClass value) {
  SetCellsInPolygon(plan, RectanglePolygon(lo, hi), value);
}

std::vector<Eigen::Vector2d> RectanglePolygon(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
}

void AddFurniturePiece(FloorPlan& plan, FurniturePiece piece) {
  plan.furniture.push_back(std::move(piece));
  RebuildSpans(plan);
}

void AddBox(FloorPlan& plan, const std::string& name, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
            double z_max) {
  AddFurniturePiece(plan, {name, RectanglePolygon(lo, hi), 0.0, z_max});
}

void AddTable(FloorPlan& plan, const std::string& name, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
              double top_z, double top_thickness, double leg_size, double leg_inset) {
  // The same expansion as authored furniture with `legs`, so tests and plans build identical tables.
  const FurnitureItem item{name, RectanglePolygon(lo, hi), top_z - top_thickness, top_z, TableLegs{leg_size, leg_inset}};
  for (FurniturePiece& piece : ExpandFurniture(item)) plan.furniture.push_back(std::move(piece));
  RebuildSpans(plan);
}

void RebuildSpans(FloorPlan& plan) {
  const GridGeometry& g = plan.grid;
  const size_t n = g.size();
  // (cell, span) pairs of all furniture, sorted by cell: one allocation instead of one per cell.
  struct CellSpan {
    uint32_t cell;
    Span span;
  };
  std::vector<CellSpan> extra;
  for (const FurniturePiece& piece : plan.furniture) {
    const Span span{static_cast<float>(piece.z_min), static_cast<float>(piece.z_max)};
    bool any = false;
    ForEachCellInPolygon(g, piece.polygon, [&](int col, int row) {
      extra.push_back({static_cast<uint32_t>(g.Index(col, row)), span});
      any = true;
    });
    if (!any && !piece.polygon.empty()) {
      // Thinner than a cell (a chair leg at 0.05 m): keep it as the cell of its centroid.
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& p : piece.polygon) c += p;
      c /= static_cast<double>(piece.polygon.size());
      int col = 0, row = 0;
      if (g.CellOf(c.x(), c.y(), &col, &row)) extra.push_back({static_cast<uint32_t>(g.Index(col, row)), span});
    }
  }
  std::sort(extra.begin(), extra.end(), [](const CellSpan& a, const CellSpan& b) {
    if (a.cell != b.cell) return a.cell < b.cell;
    if (a.span.z_min != b.span.z_min) return a.span.z_min < b.span.z_min;
    return a.span.z_max < b.span.z_max;
  });
  plan.span_begin.assign(n + 1, 0);
  plan.span_data.clear();
  plan.span_data.reserve(extra.size());
  const Span wall{0.0f, static_cast<float>(plan.wall_height)};
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    plan.span_begin[i] = static_cast<uint32_t>(plan.span_data.size());
    const bool solid = plan.cells[i] != CellClass::kFree;
    if (solid) plan.span_data.push_back(wall);
    const size_t first = plan.span_data.size();
    for (; k < extra.size() && extra[k].cell == i; ++k) {
      if (solid) continue;  // a wall already fills the cell from the floor up
      const Span& sp = extra[k].span;
      if (plan.span_data.size() > first && sp.z_min <= plan.span_data.back().z_max)
        plan.span_data.back().z_max = std::max(plan.span_data.back().z_max, sp.z_max);
      else
        plan.span_data.push_back(sp);
    }
  }
  plan.span_begin[n] = static_cast<uint32_t>(plan.span_data.size());
}

size_t CountFreeCells(const FloorPlan& plan) {
  return static_cast<size_t>(std::count(plan.cells.begin(), plan.cells.end(), CellClass::kFree));
}

}  // namespace meander::world
