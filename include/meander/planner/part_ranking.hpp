#pragma once
// Ranks the candidates for the next part by the objective (paper §10.1: "suggests where the
// first lane of the next part can be added"). The caller plans the transit to the best one with
// OMPL and, when that fails, drops it and takes the next (issue 5: "an unreachable candidate is
// dropped, not retried forever").

#include <vector>

#include "meander/planner/part_candidate.hpp"
#include "meander/planner/part_objective.hpp"
#include "meander/planner/room_segmentation.hpp"
#include "meander/planner/transit_cost_map.hpp"

namespace meander::planner {

struct RankedCandidate {
  PartCandidate candidate;
  double transit_estimate = 0.0;  // [m] from the TransitCostMap
  double score = 0.0;
};

// Worthwhile, reachable candidates, best score first (ties keep the generator's order).
std::vector<RankedCandidate> RankCandidates(const std::vector<PartCandidate>& candidates,
                                            const TransitCostMap& costs, const PartObjective& objective);

// Finish the room first (ApartmentCleanerOptions::room_first): the candidates whose first lane
// starts in the robot's room move ahead of all others, each group keeping its order. Unchanged
// when the robot stands on no room's floor.
void PutRobotsRoomFirst(std::vector<RankedCandidate>& ranked, const RoomMap& rooms, const Eigen::Vector2d& robot);

}  // namespace meander::planner
