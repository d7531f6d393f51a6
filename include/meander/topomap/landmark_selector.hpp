#pragma once
// Which landmark nodes a homing correction uses (paper §8.2, §4.1):
//  - on a lane, relative to the node of the previous lane closest to the current estimate:
//    "forward" = the `offset`-th node (3rd, about 45° ahead at 0.1 m node spacing and 0.3 m lane
//    distance) ahead in the robot's direction of travel, "backward" = the `offset`-th behind;
//    regimes: alternate forward/backward (one landmark a step), forward+backward, and
//    forward+backward+closest (the paper's best, the default); a missing forward node is
//    replaced by the backward one and vice versa (lane ends); each landmark is used once;
//  - in turns and lane switches: the compass only, against the last node of the previous lane.
// "Ahead" is decided from the lane's own node order and the current heading, so it works for
// lanes driven in either direction and for curved lanes.

#include <string>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/localization/homing_correction.hpp"
#include "meander/topomap/topo_metric_map.hpp"

namespace meander::topomap {

struct LandmarkSelectorOptions {
  // §8.2: "alternate", "forward_backward", "forward_backward_closest" (the best).
  std::string regime = "forward_backward_closest";
  int offset = 3;  // forward/backward node = offset-th from the closest (§8.2: 3rd)

  template <class V>
  void Visit(V& v) {
    v("regime", regime, {"alternate", "forward_backward", "forward_backward_closest"},
      "landmark regime on lanes (paper §8.2: forward_backward_closest is the best)");
    v("offset", offset, 1, 100, "forward/backward landmark = offset-th node from the closest (§8.2: 3)");
  }
};

struct LandmarkChoice {
  int node_id = -1;
  localization::HomingCue cue = localization::HomingCue::kBoth;
  auto operator<=>(const LandmarkChoice&) const = default;
};

class LandmarkSelector {
 public:
  // Throws InputError("", "regime", ...) for an unknown regime.
  explicit LandmarkSelector(LandmarkSelectorOptions options = {});

  // Landmarks for one correction step while driving a lane next to `previous` (home vector and
  // compass, cue kBoth), from the current estimate. Empty when `previous` has no nodes. The
  // alternate regime flips between forward and backward on every call.
  std::vector<LandmarkChoice> OnLane(const TopoMetricMap& map, const LaneKey& previous,
                                     const Pose2& estimate);
  // Compass only against the last node of `previous` (turns and lane switches, §4.1). Empty when
  // `previous` has no nodes.
  std::vector<LandmarkChoice> InTurn(const TopoMetricMap& map, const LaneKey& previous) const;

  // Restarts the alternation (call at the start of each lane so that every lane begins alike).
  void ResetAlternation() { next_forward_ = true; }

  const LandmarkSelectorOptions& options() const { return options_; }

 private:
  LandmarkSelectorOptions options_;
  bool next_forward_ = true;
};

}  // namespace meander::topomap
