#pragma once
// What a transit would make repeated (DESIGN.md §5), robot side: per cell of the planning grid,
// the share [0, 1] of the floor within half a port width that the robot believes it has cleaned
// in exactly one pass. A port driven across such floor turns it into repeated floor; floor swept
// twice or more is repeated already and costs nothing more, and uncleaned floor is a gain. The
// transit planner weighs path length by this share (TransitPlannerOptions::repeat_weight), so
// that transits keep to the corridors earlier transits have worn in rather than cross floor a
// part has cleaned once.
//
// The port sweeps a strip across the heading; the share is taken over the square of side
// port_width round the cell (a heading-free stand-in, 2k+1 cells with k = round(w/2 / res)).

#include <vector>

#include "meander/occupancy/grid_2d.hpp"
#include "meander/occupancy/port_coverage.hpp"

namespace meander::planner {

// planning: the grid the transit is planned on (the belief's projection); cleaned: the robot's
// belief of what it cleaned (any grid; looked up at each planning cell's centre). With
// uncleaned_too, floor not cleaned yet counts as well: the parts will clean it later, and a
// transit's pass over it now makes it repeated then.
std::vector<float> OncePassedShare(const occupancy::GridGeometry& planning, const occupancy::PortCoverage& cleaned,
                                   double port_width, bool uncleaned_too = false);

}  // namespace meander::planner
