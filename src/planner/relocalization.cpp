#include "meander/planner/relocalization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meander/core/angles.hpp"
#include "meander/homing/place_signature.hpp"

namespace meander::planner {

std::vector<int> SpacedNodes(const topomap::TopoMetricMap& map, double spacing) {
  std::vector<int> kept;
  for (int id = 0; id < map.size(); ++id) {
    const Eigen::Vector2d p = map.node(id).estimate.position();
    bool near = false;
    for (int k : kept) near = near || (map.node(k).estimate.position() - p).norm() < spacing;
    if (!near) kept.push_back(id);
  }
  return kept;
}

std::vector<int> ShortlistBySignature(const topomap::TopoMetricMap& map, const homing::View& current,
                                      const std::vector<int>& node_ids, int count) {
  if (count <= 0 || count >= int(node_ids.size()) || !current.image) return node_ids;
  const std::vector<float> here = homing::PlaceSignature(*current.image);
  std::vector<std::pair<double, int>> ranked;
  for (int id : node_ids) {
    const auto& image = map.node(id).view.image;
    if (image) ranked.push_back({homing::SignatureDistance(homing::PlaceSignature(*image), here), id});
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<int> out;
  for (int k = 0; k < count && k < int(ranked.size()); ++k) out.push_back(ranked[k].second);
  return out;
}

std::vector<PlaceMatch> MatchPlaces(const topomap::TopoMetricMap& map, homing::HomingMethod& homing,
                                    const homing::View& current, const std::vector<int>& node_ids) {
  std::vector<PlaceMatch> out;
  for (int id : node_ids) {
    const homing::HomingMeasurement m = homing.Home(map.node(id).view, current, std::nullopt);
    if (!m.valid || m.match_ratio <= 0.0) continue;
    out.push_back({id, m.match_ratio, m.compass});
  }
  return out;
}

RelocalizationDecision DecideRelocalization(const topomap::TopoMetricMap& map, const std::vector<PlaceMatch>& matches,
                                            const Pose2& estimate, const RelocalizationOptions& o) {
  RelocalizationDecision d;
  const PlaceMatch* best = nullptr;
  for (const PlaceMatch& m : matches) {
    if (!best || m.ratio < best->ratio) best = &m;
    if ((map.node(m.node_id).estimate.position() - estimate.position()).norm() <= o.local_radius)
      d.best_local_ratio = std::min(d.best_local_ratio, m.ratio);
  }
  if (!best) return d;
  const Pose2& node = map.node(best->node_id).estimate;
  d.best_node = best->node_id;
  d.best_ratio = best->ratio;
  d.jump_m = (node.position() - estimate.position()).norm();
  if (best->ratio > o.max_ratio || best->ratio > d.best_local_ratio - o.ratio_margin || d.jump_m < o.min_jump) return d;
  // θ_C = θ_node − θ_current (DESIGN.md §3); the position is the node's: the home vector's length
  // is unknown, and the matched node is within a few decimetres (its ratio is that low).
  d.pose = Pose2(node.x, node.y, WrapAngle(node.theta - best->compass));
  return d;
}

localization::ParticleCloud CloudAround(const Pose2& pose, int num_particles, const RelocalizationOptions& o, Rng& rng) {
  std::vector<localization::Particle> ps(static_cast<size_t>(num_particles));
  for (localization::Particle& p : ps) {
    p.x = rng.Normal(pose.x, o.position_spread);
    p.y = rng.Normal(pose.y, o.position_spread);
    p.theta = WrapAngle(rng.Normal(pose.theta, o.heading_spread));
    p.w = 1.0 / num_particles;
  }
  return localization::ParticleCloud(std::move(ps));
}

void HomingValidityWindow::Add(double travelled, bool valid) {
  results_.push_back({travelled, valid});
  last_result_ = travelled;
}

std::optional<double> HomingValidityWindow::ValidShare(double travelled, int min_attempts) {
  while (!results_.empty() && results_.front().first < travelled - window_) results_.pop_front();
  if (results_.empty() && last_result_ && travelled - *last_result_ >= window_) return 0.0;
  if (int(results_.size()) < min_attempts) return std::nullopt;
  int valid = 0;
  for (const auto& r : results_) valid += r.second;
  return double(valid) / double(results_.size());
}

}  // namespace meander::planner
