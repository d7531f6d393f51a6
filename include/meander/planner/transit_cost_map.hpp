#pragma once
// Estimated transit lengths from the robot to every place at once: Dijkstra over the belief
// cells where the inflated body fits (8-connected, steps of 1 and sqrt(2) cells). The candidate
// ranking needs a cost for dozens of candidates; an OMPL query for each would be wasteful, so
// OMPL plans only the chosen one (and the next if that fails).

#include <Eigen/Core>
#include <vector>

#include "meander/planner/footprint_checker.hpp"

namespace meander::planner {

class TransitCostMap {
 public:
  // margin: the transit margin (TransitPlannerOptions::margin); near_radius [m]: how far from
  // start (and later from a queried point) a valid cell may be, reached by a straight step.
  TransitCostMap(const FootprintChecker& checker, const Eigen::Vector2d& start, double margin,
                 double near_radius = 0.4);
  // [m] estimated path length from the start to p; +infinity when unreachable.
  double CostTo(const Eigen::Vector2d& p) const;

 private:
  const FootprintChecker& checker_;
  double near_radius_;
  std::vector<float> cost_;
};

}  // namespace meander::planner
