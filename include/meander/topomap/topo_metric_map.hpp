#pragma once
// The robot's topo-metric map (paper §1.3, §4.1, §10.1): map nodes grouped into lanes (node
// sequences in driving order) of one or more meander parts. Positions in queries are the nodes'
// estimates (`MapNode::estimate`, the robot's belief), never the truth. Lanes may have any
// geometry: nothing here assumes straight lanes or one rectangle.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "meander/topomap/map_node.hpp"

namespace meander::topomap {

class TopoMetricMap {
 public:
  // Appends `node` to the end of its lane (node.part_id, node.lane_id), assigning `id` and
  // `index_on_lane`; returns the id. If node.estimate is unset by the caller it is still taken
  // as given: the caller stores cloud.Estimate() there.
  int AddNode(MapNode node);

  int size() const { return static_cast<int>(nodes_.size()); }
  bool empty() const { return nodes_.empty(); }
  // Throws std::out_of_range for an unknown id.
  const MapNode& node(int id) const;
  // For replacing a node's cloud once its delayed correction is in (§3.6). Do not change ids,
  // part or lane.
  MapNode& mutable_node(int id);
  std::span<const MapNode> nodes() const { return nodes_; }

  bool HasLane(const LaneKey& lane) const { return lanes_.count(lane) != 0; }
  // Node ids of a lane in driving order; empty for an unknown lane.
  std::span<const int> LaneNodes(const LaneKey& lane) const;
  std::vector<LaneKey> Lanes() const;  // sorted

  // The node of `lane` whose estimate is closest to `position`; nullopt for an empty lane.
  std::optional<int> ClosestOnLane(const LaneKey& lane, const Eigen::Vector2d& position) const;
  // The node `k` places after (k > 0) or before (k < 0) `node_id` in its lane's driving order;
  // nullopt beyond either end.
  std::optional<int> Offset(int node_id, int k) const;
  std::optional<int> LastOfLane(const LaneKey& lane) const;
  std::optional<int> FirstOfLane(const LaneKey& lane) const;

  // Ids of all nodes (any part, any lane) within `radius` of `position`, nearest first.
  std::vector<int> NodesWithin(const Eigen::Vector2d& position, double radius) const;
  // For correcting against landmarks spread around a position (transit paths, new parts,
  // §10.1): the nearest node within `radius` in each of `sectors` equal angular sectors around
  // `position` (sector 0 starts at angle 0 of the map frame). Ids nearest first; at most
  // `sectors` ids; sectors without a node are skipped.
  std::vector<int> NodesAround(const Eigen::Vector2d& position, double radius, int sectors) const;
  // The same among the nodes `accept` takes (nodes it refuses do not hide others in their sector).
  std::vector<int> NodesAround(const Eigen::Vector2d& position, double radius, int sectors,
                               const std::function<bool(const MapNode&)>& accept) const;

 private:
  std::vector<MapNode> nodes_;
  std::map<LaneKey, std::vector<int>> lanes_;
};

}  // namespace meander::topomap
