#pragma once
// A hand-made two-lane map in the paper's layout (§8.2): lane 0 along y = 0 driven in +x with
// nodes at x = 0.0, 0.1, ..., 1.9 (ids 0..19); lane 1 along y = 0.3 driven in −x with nodes at
// x = 1.9, 1.8, ..., 0.0 (ids 20..39).

#include "meander/topomap/topo_metric_map.hpp"

namespace meander::topomap::testing {

inline MapNode NodeAt(int part, int lane, const Pose2& p) {
  MapNode n;
  n.part_id = part;
  n.lane_id = lane;
  n.cloud = localization::ParticleCloud::AtPose(p, 10);
  n.estimate = p;
  return n;
}

inline TopoMetricMap TwoLaneMap() {
  TopoMetricMap map;
  for (int k = 0; k < 20; ++k) map.AddNode(NodeAt(0, 0, {0.1 * k, 0.0, 0.0}));
  for (int k = 0; k < 20; ++k) map.AddNode(NodeAt(0, 1, {1.9 - 0.1 * k, 0.3, kPi}));
  return map;
}

}  // namespace meander::topomap::testing
