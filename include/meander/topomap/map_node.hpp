#pragma once
// A node of the topo-metric map (paper §1.3, §4.1): a place characterised by the panoramic view
// captured there (a snapshot image, or for the homing noise model only the capture id) and by
// the robot's position estimate at that moment as a particle cloud. Nodes are stored every
// D = 0.1 m on a lane and never updated afterwards (§4.1: not a full SLAM method).

#include <ostream>

#include "meander/core/pose2.hpp"
#include "meander/core/sensor_data.hpp"
#include "meander/homing/homing_method.hpp"
#include "meander/localization/particle_cloud.hpp"

namespace meander::topomap {

// A lane is identified by its part and its index within the part.
struct LaneKey {
  int part_id = 0;
  int lane_id = 0;
  auto operator<=>(const LaneKey&) const = default;
};

inline std::ostream& operator<<(std::ostream& os, const LaneKey& k) {
  return os << "Lane(part " << k.part_id << ", lane " << k.lane_id << ")";
}

struct MapNode {
  int id = -1;             // assigned by TopoMetricMap::AddNode, dense from 0
  int part_id = 0;         // meander part (DESIGN.md §2; §10.1 of the paper)
  int lane_id = 0;         // lane within the part, 0 = the first lane
  int index_on_lane = -1;  // assigned by AddNode: 0, 1, ... in the order of driving
  homing::View view;       // snapshot (image or capture id)
  localization::ParticleCloud cloud;  // the landmark's particle cloud (§3.3)
  Pose2 estimate;          // cloud.Estimate() at storage time (§4.2), cached for queries
  RangeScan ranges;        // range readings at the node (for the occupancy map, §10.1)
  SimTime stamp = 0.0;     // [s]

  LaneKey lane() const { return {part_id, lane_id}; }
};

}  // namespace meander::topomap
