#include "meander/planner/edge_band.hpp"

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

}  // namespace meander::planner
