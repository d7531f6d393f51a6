#pragma once
// Hand-made belief maps for the planner tests: rooms of known-free cells with occupied walls,
// unknown outside.

#include <Eigen/Core>
#include <cmath>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner::testing {

// A grid over [x0, x1] x [y0, y1], every cell `fill`.
inline occupancy::OccupancyGrid2D MakeBelief(double x0, double y0, double x1, double y1, double res,
                                             occupancy::CellState fill) {
  occupancy::OccupancyGrid2D g;
  g.geometry.resolution = res;
  g.geometry.origin_x = x0;
  g.geometry.origin_y = y0;
  g.geometry.width = int(std::lround((x1 - x0) / res));
  g.geometry.height = int(std::lround((y1 - y0) / res));
  g.cells.assign(g.geometry.size(), fill);
  return g;
}

// Sets the cells whose centres lie in [lo, hi].
inline void SetRect(occupancy::OccupancyGrid2D& g, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                    occupancy::CellState s) {
  for (int r = 0; r < g.geometry.height; ++r)
    for (int c = 0; c < g.geometry.width; ++c) {
      const Eigen::Vector2d p = g.geometry.CellCenter(c, r);
      if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y())
        g.cells[g.geometry.Index(c, r)] = s;
    }
}

// A free room [lo, hi] with a 0.1 m occupied wall ring around it.
inline void AddRoom(occupancy::OccupancyGrid2D& g, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  SetRect(g, lo - Eigen::Vector2d(0.1, 0.1), hi + Eigen::Vector2d(0.1, 0.1), occupancy::CellState::kOccupied);
  SetRect(g, lo, hi, occupancy::CellState::kFree);
}

// True when the disk (centre, radius) touches no non-free cell's square (exact disk-square test).
inline bool DiskOverKnownFree(const occupancy::OccupancyGrid2D& g, const Eigen::Vector2d& p, double radius) {
  const auto& geo = g.geometry;
  int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
  geo.CellOf(p.x() - radius, p.y() - radius, &c0, &r0);
  geo.CellOf(p.x() + radius, p.y() + radius, &c1, &r1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      if (g.At(c, r) == occupancy::CellState::kFree) continue;
      const Eigen::Vector2d lo(geo.origin_x + c * geo.resolution, geo.origin_y + r * geo.resolution);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d(geo.resolution, geo.resolution);
      const Eigen::Vector2d q = p.cwiseMax(lo).cwiseMin(hi);
      if ((q - p).norm() < radius) return false;
    }
  return true;
}

}  // namespace meander::planner::testing
