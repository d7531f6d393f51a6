#include "meander/planner/edge_band.hpp"

#include <cmath>

#include "meander/occupancy/distance_transform.hpp"

namespace meander::planner {

std::vector<uint8_t> EdgePassBand(const occupancy::OccupancyGrid2D& grid, double band) {
  std::vector<uint8_t> occupied(grid.cells.size());
  for (size_t i = 0; i < occupied.size(); ++i) occupied[i] = grid.cells[i] == occupancy::CellState::kOccupied;
  const std::vector<float> dist = occupancy::DistanceToMask(grid.geometry, occupied);
  std::vector<uint8_t> out(dist.size());
  for (size_t i = 0; i < dist.size(); ++i) out[i] = dist[i] <= band;
  return out;
}

std::vector<size_t> EdgeBandAlongTrail(const occupancy::OccupancyGrid2D& grid, const std::vector<Eigen::Vector2d>& trail,
                                       double band, double reach) {
  const occupancy::GridGeometry& g = grid.geometry;
  const std::vector<uint8_t> in_band = EdgePassBand(grid, band);
  std::vector<uint8_t> taken(g.size(), 0);
  std::vector<size_t> out;
  const int k = int(std::ceil(reach / g.resolution));
  for (const Eigen::Vector2d& t : trail) {
    int tc = 0, tr = 0;
    g.CellOf(t.x(), t.y(), &tc, &tr);
    for (int r = tr - k; r <= tr + k; ++r)
      for (int c = tc - k; c <= tc + k; ++c) {
        if (!g.Contains(c, r)) continue;
        const size_t i = g.Index(c, r);
        if (taken[i] || !in_band[i] || grid.cells[i] != occupancy::CellState::kFree) continue;
        if ((g.CellCenter(c, r) - t).norm() > reach) continue;
        taken[i] = 1;
        out.push_back(i);
      }
  }
  return out;
}

}  // namespace meander::planner
