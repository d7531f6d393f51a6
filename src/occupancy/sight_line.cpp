#include "meander/occupancy/sight_line.hpp"

#include <cmath>
#include <limits>

namespace meander::occupancy {

bool SightLineClear(const OccupancyGrid2D& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    double end_margin) {
  const GridGeometry& g = grid.geometry;
  const double res = g.resolution;
  const auto blocks = [&](int col, int row) {
    if (grid.At(col, row) != CellState::kOccupied) return false;
    const Eigen::Vector2d c = g.CellCenter(col, row);
    return (c - a).norm() > end_margin && (c - b).norm() > end_margin;
  };
  int col = 0, row = 0, col_end = 0, row_end = 0;
  g.CellOf(a.x(), a.y(), &col, &row);
  g.CellOf(b.x(), b.y(), &col_end, &row_end);
  if (blocks(col, row)) return false;
  const Eigen::Vector2d d = b - a;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_c = d.x() > 0 ? 1 : -1, step_r = d.y() > 0 ? 1 : -1;
  // Parameter t in [0, 1] along a→b at which the segment crosses the next column / row border.
  const double next_x = g.origin_x + (col + (step_c > 0 ? 1 : 0)) * res;
  const double next_y = g.origin_y + (row + (step_r > 0 ? 1 : 0)) * res;
  double t_max_c = d.x() != 0.0 ? (next_x - a.x()) / d.x() : kInf;
  double t_max_r = d.y() != 0.0 ? (next_y - a.y()) / d.y() : kInf;
  const double t_delta_c = d.x() != 0.0 ? res / std::abs(d.x()) : kInf;
  const double t_delta_r = d.y() != 0.0 ? res / std::abs(d.y()) : kInf;
  // At most one step per crossed border; the bound guards against rounding at the very end.
  const int max_steps = std::abs(col_end - col) + std::abs(row_end - row) + 2;
  for (int i = 0; i < max_steps && (col != col_end || row != row_end); ++i) {
    if (t_max_c < t_max_r) {
      if (t_max_c > 1.0) break;
      col += step_c;
      t_max_c += t_delta_c;
    } else {
      if (t_max_r > 1.0) break;
      row += step_r;
      t_max_r += t_delta_r;
    }
    if (blocks(col, row)) return false;
  }
  return true;
}

}  // namespace meander::occupancy
