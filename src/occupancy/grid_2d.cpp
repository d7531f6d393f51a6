#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

OccupancyGrid2D FillUnknownPinholes(const OccupancyGrid2D& grid, int min_free_neighbours, int passes) {
  OccupancyGrid2D cur = grid;
  const GridGeometry& g = grid.geometry;
  for (int pass = 0; pass < passes; ++pass) {
    OccupancyGrid2D next = cur;
    bool changed = false;
    for (int r = 0; r < g.height; ++r)
      for (int c = 0; c < g.width; ++c) {
        if (cur.cells[g.Index(c, r)] != CellState::kUnknown) continue;
        int free = 0;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc)
            if ((dr || dc) && cur.At(c + dc, r + dr) == CellState::kFree) ++free;
        if (free >= min_free_neighbours) {
          next.cells[g.Index(c, r)] = CellState::kFree;
          changed = true;
        }
      }
    cur = std::move(next);
    if (!changed) break;
  }
  return cur;
}

}  // namespace meander::occupancy
