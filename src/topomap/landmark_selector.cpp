#include "meander/topomap/landmark_selector.hpp"

#include <algorithm>
#include <cmath>

#include "meander/core/error.hpp"

namespace meander::topomap {

LandmarkSelector::LandmarkSelector(LandmarkSelectorOptions options) : options_(std::move(options)) {
  if (options_.regime != "alternate" && options_.regime != "forward_backward" &&
      options_.regime != "forward_backward_closest")
    throw InputError("", "landmarks.regime",
                     "'" + options_.regime +
                         "' is not one of alternate, forward_backward, forward_backward_closest");
  if (options_.offset < 1)
    throw InputError("", "landmarks.offset", "must be >= 1, got " + std::to_string(options_.offset));
}

namespace {

// +1 if "ahead of the robot" is increasing node index on the lane, -1 otherwise: the sign of the
// lane's local direction (around the closest node) projected on the current heading. The
// previous lane is normally driven the other way (meander), but nothing here relies on that.
int AheadDirection(const TopoMetricMap& map, int closest, const Pose2& estimate) {
  const std::optional<int> next = map.Offset(closest, 1);
  const std::optional<int> prev = map.Offset(closest, -1);
  const int a = prev.value_or(closest), b = next.value_or(closest);
  const Eigen::Vector2d d = map.node(b).estimate.position() - map.node(a).estimate.position();
  const Eigen::Vector2d h(std::cos(estimate.theta), std::sin(estimate.theta));
  return d.dot(h) >= 0.0 ? 1 : -1;
}

}  // namespace

std::vector<LandmarkChoice> LandmarkSelector::OnLane(const TopoMetricMap& map,
                                                     const LaneKey& previous,
                                                     const Pose2& estimate) {
  const std::optional<int> closest = map.ClosestOnLane(previous, estimate.position());
  if (!closest) return {};
  const int dir = AheadDirection(map, *closest, estimate);
  std::optional<int> fwd = map.Offset(*closest, dir * options_.offset);
  std::optional<int> bwd = map.Offset(*closest, -dir * options_.offset);
  // §8.2: at the lane end a missing forward view is replaced by the backward one, at the lane
  // start a missing backward view by the forward one.
  if (!fwd) fwd = bwd;
  if (!bwd) bwd = fwd;

  std::vector<int> ids;
  if (options_.regime == "alternate") {
    const std::optional<int> pick = next_forward_ ? fwd : bwd;
    next_forward_ = !next_forward_;
    // A lane shorter than the offset on both sides leaves only the closest node.
    ids.push_back(pick.value_or(*closest));
  } else {
    if (fwd) ids.push_back(*fwd);
    if (bwd) ids.push_back(*bwd);
    if (options_.regime == "forward_backward_closest" || ids.empty()) ids.push_back(*closest);
  }
  // A substituted landmark would otherwise count twice (squaring its likelihood, eq. 7).
  std::vector<LandmarkChoice> out;
  for (int id : ids) {
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [id](const LandmarkChoice& c) { return c.node_id == id; });
    if (!seen) out.push_back({id, localization::HomingCue::kBoth});
  }
  return out;
}

std::vector<LandmarkChoice> LandmarkSelector::InTurn(const TopoMetricMap& map,
                                                     const LaneKey& previous) const {
  const std::optional<int> last = map.LastOfLane(previous);
  if (!last) return {};
  return {{*last, localization::HomingCue::kCompass}};
}

}  // namespace meander::topomap
