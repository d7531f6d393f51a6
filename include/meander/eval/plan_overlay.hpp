#pragma once
// A picture over the true plan: the plan drawn as the background, and a walk over every picture
// pixel inside a grid's extent with the world point at the pixel's centre. The coverage, belief
// and repeated-floor pictures are all overlays of this kind.

#include <algorithm>
#include <cmath>

#include "meander/eval/coverage_drawing.hpp"
#include "meander/io/canvas.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::eval {

struct PlanCanvas {
  io::Canvas canvas;
  double ppm;  // pixels per metre
};

PlanCanvas DrawPlanBackground(const world::FloorPlan& plan, const CoverageDrawOptions& options);

// fn(column, row, x, y) for every pixel over the grid g (any geometry with origin_x, origin_y,
// x_max(), y_max()).
template <class Geometry, class PixelFn>
void ForEachPixelOver(const io::Canvas& canvas, double ppm, const Geometry& g, PixelFn fn) {
  const Eigen::Vector2d p0 = canvas.ToPixel({g.origin_x, g.y_max()});
  const Eigen::Vector2d p1 = canvas.ToPixel({g.x_max(), g.origin_y});
  const int c0 = std::max(0, int(std::floor(p0.x()))), c1 = std::min(canvas.width(), int(std::ceil(p1.x())));
  const int r0 = std::max(0, int(std::floor(p0.y()))), r1 = std::min(canvas.height(), int(std::ceil(p1.y())));
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) {
      const double x = g.origin_x + (c + 0.5 - p0.x()) / ppm;
      const double y = g.y_max() - (r + 0.5 - p0.y()) / ppm;
      fn(c, r, x, y);
    }
  }
}

// fn(column, row, cell index) for every pixel over a cell of the grid g.
template <class Geometry, class CellFn>
void ForEachCellPixel(const io::Canvas& canvas, double ppm, const Geometry& g, CellFn fn) {
  ForEachPixelOver(canvas, ppm, g, [&](int c, int r, double x, double y) {
    int col = 0, row = 0;
    g.CellOf(x, y, &col, &row);
    if (g.Contains(col, row)) fn(c, r, g.Index(col, row));
  });
}

}  // namespace meander::eval
