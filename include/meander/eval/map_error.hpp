#pragma once
// The robot's occupancy map against the plan it mapped (issue 37's yardstick for the belief map,
// docs/MEASURES.md "The belief map against the truth"). World side. Two shares:
//   found: of the true obstacle boundary (cells that block the body, beside free floor connected
//          to where the robot could be), the share within `found_distance` of a cell the robot's
//          map has occupied: the walls and furniture the robot drew where they are;
//   far:   of the robot's occupied cells, the share more than `far_distance` from every true
//          obstacle: walls drawn where there are none, the second line of a doubled wall.
// Distances are between cell centres, each grid's own (the plan's and the belief's): a true
// boundary cell is looked up in the belief grid's cell that holds its centre.

#include <cstdint>
#include <vector>

#include "meander/eval/coverage.hpp"
#include "meander/occupancy/grid_2d.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::eval {

struct MapErrorOptions {
  double found_distance = 0.1;  // [m] a true boundary cell this near a belief wall is found (issue 37)
  double far_distance = 0.15;   // [m] a belief wall this far from every true obstacle is wrong (issue 37)
  double body_height = 0.1;     // [m] obstacles are what blocks below the body's top (§5.1)
};

struct MapErrorReport {
  int true_boundary_cells = 0;
  double found_share = 0.0;    // 0..1 (0 when there is no boundary)
  int belief_occupied_cells = 0;
  double far_share = 0.0;      // 0..1 (0 when the belief has no occupied cell)
  double mean_offset_m = 0.0;  // [m] belief occupied cells' mean distance to the nearest true obstacle
  double p95_offset_m = 0.0;   // [m] its 95th percentile (nearest rank)
  // For the picture: per plan cell 0 = no boundary, 1 = found, 2 = missed; per belief cell
  // 0 = not occupied, 1 = near a true obstacle, 2 = far.
  std::vector<uint8_t> boundary;
  std::vector<uint8_t> belief;
};

MapErrorReport EvaluateMapError(const world::FloorPlan& plan, const CleanableFloor& floor,
                                const occupancy::OccupancyGrid2D& belief, const MapErrorOptions& options = {});

}  // namespace meander::eval
