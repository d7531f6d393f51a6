#pragma once
// The likelihood field of the robot's own occupancy map (localization/map_range_correction.hpp):
// per cell of the 2-D view, the distance to its nearest occupied cell. Robot side: built from the
// belief, never from the plan. Pure function.

#include "meander/localization/map_range_correction.hpp"
#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

localization::LikelihoodField MapLikelihoodField(const occupancy::OccupancyGrid2D& belief);

}  // namespace meander::planner
