#pragma once
// A 2-D grid of the robot's own making (robot side: the world's GridGeometry is the truth's and
// must not be included here, DESIGN.md §2). Same convention as the world's grid so that the two
// can be compared on the evaluation side: cell (col, row) covers
// x in [origin_x + col*res, origin_x + (col+1)*res), y likewise; row 0 is the LOWEST y.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <vector>

namespace meander::occupancy {

struct GridGeometry {
  int width = 0;            // cells along x
  int height = 0;           // cells along y
  double resolution = 0.0;  // [m] cell side
  double origin_x = 0.0;    // [m] world x of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;    // [m]

  size_t size() const { return size_t(width) * size_t(height); }
  bool Contains(int col, int row) const { return col >= 0 && row >= 0 && col < width && row < height; }
  size_t Index(int col, int row) const { return size_t(row) * size_t(width) + size_t(col); }
  Eigen::Vector2d CellCenter(int col, int row) const {
    return {origin_x + (col + 0.5) * resolution, origin_y + (row + 0.5) * resolution};
  }
  Eigen::Vector2d CellCenter(size_t index) const {
    return CellCenter(int(index % size_t(width)), int(index / size_t(width)));
  }
  // Cell containing (x, y) (may be outside the grid; check with Contains).
  void CellOf(double x, double y, int* col, int* row) const {
    *col = static_cast<int>(std::floor((x - origin_x) / resolution));
    *row = static_cast<int>(std::floor((y - origin_y) / resolution));
  }
  double x_max() const { return origin_x + width * resolution; }
  double y_max() const { return origin_y + height * resolution; }
  double cell_area() const { return resolution * resolution; }
};

inline std::ostream& operator<<(std::ostream& os, const GridGeometry& g) {
  return os << "GridGeometry(" << g.width << "x" << g.height << " @" << g.resolution << " m, origin "
            << g.origin_x << ", " << g.origin_y << ")";
}

// What the robot knows of a floor cell (nav2's trinary semantics).
enum class CellState : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

struct OccupancyGrid2D {
  GridGeometry geometry;
  std::vector<CellState> cells;  // geometry.size() entries

  CellState At(int col, int row) const {
    return geometry.Contains(col, row) ? cells[geometry.Index(col, row)] : CellState::kUnknown;
  }
  // The state of the cell containing a world point; outside the grid = unknown.
  CellState AtPoint(const Eigen::Vector2d& p) const {
    int c = 0, r = 0;
    geometry.CellOf(p.x(), p.y(), &c, &r);
    return At(c, r);
  }
  size_t Count(CellState s) const {
    size_t n = 0;
    for (CellState c : cells) n += (c == s);
    return n;
  }
};

}  // namespace meander::occupancy

namespace meander::occupancy {

// Closes the pinholes a sparse ring of beams leaves in seen free space: an unknown cell with at
// least min_free_neighbours of its 8 neighbours free becomes free, repeated `passes` times.
// Occupied cells never change, and a pinhole next to an obstacle stays unknown unless enough free
// cells surround it. For planning views; the octree itself keeps what was measured.
OccupancyGrid2D FillUnknownPinholes(const OccupancyGrid2D& grid, int min_free_neighbours = 6, int passes = 2);

}  // namespace meander::occupancy
