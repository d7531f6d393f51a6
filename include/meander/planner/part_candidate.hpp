#pragma once
// The robot's own account of its finished meander parts, as the upper layer needs it (paper
// §10.1), and a candidate for the next part. Robot side: positions are ESTIMATES (the nodes'
// particle-cloud means), ids are the topo-metric map's. The app converts topomap::TopoMetricMap
// into PlannerPart lists, so that the planner does not depend on the map's internals.

#include <Eigen/Core>
#include <optional>
#include <ostream>
#include <vector>

#include "meander/core/pose2.hpp"

namespace meander::planner {

struct PlannerNode {
  int id = -1;                // topo-metric map node id
  Eigen::Vector2d position;   // [m] estimated
};

struct PlannerLane {
  int lane_id = 0;
  std::vector<PlannerNode> nodes;  // in the order of driving
};

struct PlannerPart {
  int part_id = 0;
  std::vector<PlannerLane> lanes;  // lane 0 first
};

// Which border of an existing part a candidate's first lane runs along.
enum class BorderKind {
  kBeyondLastLane,   // parallel to the part's lanes, past its last lane
  kBeforeFirstLane,  // parallel, on the other side of its first lane
  kLaneStarts,       // across the part's lanes, past the ends with the smaller lane coordinate
  kLaneEnds,         // across, past the ends with the larger lane coordinate
  kNodeFrontier,     // a lane distance from some nodes, across one of the part's axes (irregular parts)
  kFreeFloor,        // anywhere on known-free, uncleaned floor (when no border candidate is worth a part)
  kAlongWall,        // along a wall of the belief map, the body close to it (§4.1), lanes stepping away
};
const char* ToString(BorderKind k);

struct PartCandidate {
  int parent_part = -1;
  BorderKind border = BorderKind::kBeyondLastLane;
  Pose2 start;                  // first lane's start, heading = lane direction (estimated frame)
  double first_lane_length = 0.0;  // [m] free length along the border (never beyond it)
  int side = +1;                // +1: further lanes to the LEFT of the first lane's heading, -1: right
  // The border nodes that serve as the first lane's "previous lane" (§10.1), ordered along the
  // first lane's heading.
  std::vector<int> border_node_ids;
  // When the border is one lane of the parent (kBeyondLastLane, kBeforeFirstLane): that lane.
  std::optional<int> border_lane_id;
  // The part this candidate would make, as predicted on the belief map: lanes (start, end) at
  // the lane distance, each never longer than the one before (§10.1).
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> predicted_lanes;
  double gain_m2 = 0.0;         // [m^2] uncleaned floor the predicted part would sweep
  // [m^2] all floor (cleaned or not, known free or unknown) the port would sweep along the
  // predicted lanes, each cell once: swept_m2 - gain_m2 is what the part would clean again.
  double swept_m2 = 0.0;
};

inline std::ostream& operator<<(std::ostream& os, const PartCandidate& c) {
  return os << "PartCandidate(part " << c.parent_part << " " << ToString(c.border) << ", start " << c.start
            << ", lane " << c.first_lane_length << " m, side " << c.side << ", " << c.predicted_lanes.size()
            << " lanes, gain " << c.gain_m2 << " m^2)";
}

}  // namespace meander::planner
