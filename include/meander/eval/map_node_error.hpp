#pragma once
// How far the robot's map nodes lie from where their views were truly taken (issue 37's
// yardstick for the map itself, where localization_trace measures the estimate over time). World
// side: each node's final estimate (after every correction the robot made to its map) against
// the true pose of its view's capture.

#include <utility>
#include <vector>

#include "meander/core/pose2.hpp"

namespace meander::eval {

struct MapNodeErrorSummary {
  int nodes = 0;
  double mean_m = 0.0;           // [m] mean position error
  double p95_m = 0.0;            // [m] 95th percentile (nearest rank)
  double max_m = 0.0;            // [m]
  double far_share = 0.0;        // share more than kLostPositionError (0.3 m) off
  double heading_p95_rad = 0.0;  // [rad] 95th percentile of the absolute heading error
};

// (estimate, truth) per node; empty gives zeros.
MapNodeErrorSummary SummarizeMapNodeErrors(const std::vector<std::pair<Pose2, Pose2>>& estimate_truth);

}  // namespace meander::eval
