#pragma once
// Uncleaned floor too narrow to be worth a part (robot side, on the belief map). The robot's
// cleaned map is drawn at estimated poses; where the estimate of one lane is a few centimetres
// off the next, or one part's lanes meet another's, the map keeps one- and two-cell lines of
// "uncleaned" floor that the port really swept. A part's predicted lanes cross dozens of them and
// add them up to a square metre of gain, and the part, whose lanes end at the first cleaned strip
// ahead, then cleans nothing: in the empty HouseExpo room 75555..., noise model, 124 parts after
// the first four cleaned 0.0-0.1 m² each against 0.1-2 m² predicted (session 22). Pure function.

#include <cstdint>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"
#include "meander/occupancy/port_coverage.hpp"

namespace meander::planner {

// Non-zero for every cell of `belief` that is not seen occupied and not cleaned in `cleaned` but
// lies in no min_width × min_width square (rounded to whole cells, at least 2) of such cells:
// the cells a morphological opening of the uncleaned floor removes. Strips at least min_width
// wide, and whatever joins them, stay. min_width <= one cell: none.
std::vector<uint8_t> UncleanedSlivers(const occupancy::OccupancyGrid2D& belief, const occupancy::PortCoverage& cleaned,
                                      double min_width);

}  // namespace meander::planner
