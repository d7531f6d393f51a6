#pragma once
// When no candidate for the next part can be reached, the cleaner may back out along its trail
// and decide again from there (ApartmentCleaner). This says whether that can help at all.

#include <Eigen/Core>
#include <vector>

#include "meander/planner/transit_cost_map.hpp"

namespace meander::planner {

// worthwhile_starts: the starts of the candidates worth a part that are not dropped for good;
// costs: the transit cost map from the estimate (the most permissive margin tried); dock: the
// dock's position in the robot's frame.
//
// True when the robot is walled in by its own belief (the dock unreachable: a lane or a bump
// left the body in a corner of it, and the way back leads out), or when a worthwhile start is
// reachable in the cost map (it failed only in OMPL or by bumps, and may work from elsewhere).
// False when every worthwhile start is cut off from the region the robot and the dock are in:
// wherever the robot backs out to within that region, the belief keeps them unreachable.
bool BackingOutCanHelp(const std::vector<Eigen::Vector2d>& worthwhile_starts, const TransitCostMap& costs,
                       const Eigen::Vector2d& dock);

}  // namespace meander::planner
