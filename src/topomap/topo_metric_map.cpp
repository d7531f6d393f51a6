#include "meander/topomap/topo_metric_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "meander/core/angles.hpp"

namespace meander::topomap {

int TopoMetricMap::AddNode(MapNode node) {
  node.id = static_cast<int>(nodes_.size());
  std::vector<int>& lane = lanes_[node.lane()];
  node.index_on_lane = static_cast<int>(lane.size());
  lane.push_back(node.id);
  nodes_.push_back(std::move(node));
  return nodes_.back().id;
}

const MapNode& TopoMetricMap::node(int id) const {
  if (id < 0 || id >= size())
    throw std::out_of_range("TopoMetricMap: no node " + std::to_string(id) + " (size " +
                            std::to_string(size()) + ")");
  return nodes_[static_cast<size_t>(id)];
}

MapNode& TopoMetricMap::mutable_node(int id) {
  node(id);  // range check
  return nodes_[static_cast<size_t>(id)];
}

std::span<const int> TopoMetricMap::LaneNodes(const LaneKey& lane) const {
  const auto it = lanes_.find(lane);
  if (it == lanes_.end()) return {};
  return it->second;
}

std::vector<LaneKey> TopoMetricMap::Lanes() const {
  std::vector<LaneKey> keys;
  keys.reserve(lanes_.size());
  for (const auto& [k, ids] : lanes_) keys.push_back(k);
  return keys;
}

std::optional<int> TopoMetricMap::ClosestOnLane(const LaneKey& lane,
                                                const Eigen::Vector2d& position) const {
  std::optional<int> best;
  double best_d2 = HUGE_VAL;
  for (int id : LaneNodes(lane)) {
    const double d2 = (nodes_[static_cast<size_t>(id)].estimate.position() - position).squaredNorm();
    // Strict < keeps the earliest node on ties: deterministic.
    if (d2 < best_d2) {
      best_d2 = d2;
      best = id;
    }
  }
  return best;
}

std::optional<int> TopoMetricMap::Offset(int node_id, int k) const {
  const MapNode& n = node(node_id);
  const std::span<const int> lane = LaneNodes(n.lane());
  const long idx = static_cast<long>(n.index_on_lane) + k;
  if (idx < 0 || idx >= static_cast<long>(lane.size())) return std::nullopt;
  return lane[static_cast<size_t>(idx)];
}

std::optional<int> TopoMetricMap::LastOfLane(const LaneKey& lane) const {
  const std::span<const int> ids = LaneNodes(lane);
  if (ids.empty()) return std::nullopt;
  return ids.back();
}

std::optional<int> TopoMetricMap::FirstOfLane(const LaneKey& lane) const {
  const std::span<const int> ids = LaneNodes(lane);
  if (ids.empty()) return std::nullopt;
  return ids.front();
}

std::vector<int> TopoMetricMap::NodesWithin(const Eigen::Vector2d& position, double radius) const {
  std::vector<std::pair<double, int>> hits;
  const double r2 = radius * radius;
  for (const MapNode& n : nodes_) {
    const double d2 = (n.estimate.position() - position).squaredNorm();
    if (d2 <= r2) hits.emplace_back(d2, n.id);
  }
  std::sort(hits.begin(), hits.end());
  std::vector<int> ids;
  ids.reserve(hits.size());
  for (const auto& [d2, id] : hits) ids.push_back(id);
  return ids;
}

std::vector<int> TopoMetricMap::NodesAround(const Eigen::Vector2d& position, double radius,
                                            int sectors) const {
  return NodesAround(position, radius, sectors, [](const MapNode&) { return true; });
}

std::vector<int> TopoMetricMap::NodesAround(const Eigen::Vector2d& position, double radius, int sectors,
                                            const std::function<bool(const MapNode&)>& accept) const {
  if (sectors < 1) throw std::invalid_argument("TopoMetricMap::NodesAround: sectors must be >= 1");
  std::vector<std::pair<double, int>> best(static_cast<size_t>(sectors), {HUGE_VAL, -1});
  const double r2 = radius * radius;
  for (const MapNode& n : nodes_) {
    const Eigen::Vector2d d = n.estimate.position() - position;
    const double d2 = d.squaredNorm();
    if (d2 > r2 || !accept(n)) continue;
    const double a = WrapAngle2Pi(std::atan2(d.y(), d.x()));
    const int s = std::min(sectors - 1, static_cast<int>(a / kTwoPi * sectors));
    if (d2 < best[static_cast<size_t>(s)].first) best[static_cast<size_t>(s)] = {d2, n.id};
  }
  std::sort(best.begin(), best.end());
  std::vector<int> ids;
  for (const auto& [d2, id] : best)
    if (id >= 0) ids.push_back(id);
  return ids;
}

}  // namespace meander::topomap
