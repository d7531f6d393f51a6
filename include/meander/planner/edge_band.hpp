#pragma once
// The floor the edge pass will clean (robot side, on the belief map): the band along what the
// robot has seen occupied. The pass's port reaches 0.02-0.32 m from the wall it follows; a part
// that counted this band as its gain would chase it with two-lane parts along every wall, each
// reached by a transit, and the pass would clean it again. Pure function.

#include <cstdint>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

// Non-zero for every cell whose centre is within `band` [m] of an occupied cell's centre.
std::vector<uint8_t> EdgePassBand(const occupancy::OccupancyGrid2D& grid, double band);

}  // namespace meander::planner
