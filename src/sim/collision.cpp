#include "meander/sim/collision.hpp"

#include <algorithm>
#include <cmath>

namespace meander::sim {

bool DiskCollides(const world::FloorPlan& plan, const Eigen::Vector2d& centre, double radius,
                  double body_height) {
  const world::GridGeometry& g = plan.grid;
  const int c0 = static_cast<int>(std::floor((centre.x() - radius - g.origin_x) / g.resolution));
  const int c1 = static_cast<int>(std::floor((centre.x() + radius - g.origin_x) / g.resolution));
  const int r0 = static_cast<int>(std::floor((centre.y() - radius - g.origin_y) / g.resolution));
  const int r1 = static_cast<int>(std::floor((centre.y() + radius - g.origin_y) / g.resolution));
  const double r2 = radius * radius;
  for (int row = r0; row <= r1; ++row) {
    for (int col = c0; col <= c1; ++col) {
      // Closest point of the cell square to the centre.
      const double lx = g.origin_x + col * g.resolution, ly = g.origin_y + row * g.resolution;
      const double px = std::clamp(centre.x(), lx, lx + g.resolution);
      const double py = std::clamp(centre.y(), ly, ly + g.resolution);
      const double d2 = (px - centre.x()) * (px - centre.x()) + (py - centre.y()) * (py - centre.y());
      if (d2 >= r2) continue;  // touching exactly is not overlapping
      if (!g.Contains(col, row)) return true;
      if (plan.BlocksBelow(g.Index(col, row), body_height)) return true;
    }
  }
  return false;
}

}  // namespace meander::sim
