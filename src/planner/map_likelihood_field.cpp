#include "meander/planner/map_likelihood_field.hpp"

#include "meander/occupancy/distance_transform.hpp"

namespace meander::planner {

localization::LikelihoodField MapLikelihoodField(const occupancy::OccupancyGrid2D& belief) {
  const occupancy::GridGeometry& g = belief.geometry;
  std::vector<uint8_t> occupied(g.size());
  for (size_t i = 0; i < g.size(); ++i) occupied[i] = belief.cells[i] == occupancy::CellState::kOccupied;
  localization::LikelihoodField f;
  f.origin_x = g.origin_x;
  f.origin_y = g.origin_y;
  f.resolution = g.resolution;
  f.width = g.width;
  f.height = g.height;
  f.distance = occupancy::DistanceToMask(g, occupied);
  return f;
}

}  // namespace meander::planner
