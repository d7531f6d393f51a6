#pragma once
// Finding the robot's place again in its own map when the estimate has left it (not in the paper;
// docs/RESULTS.md, session 12). Robot side: only the robot's map nodes, its current view and its
// homing method.
//
// Why: a whole-apartment run ends with an edge pass of about 90 m along the walls; when the
// estimate drifts there by more than the landmark radius, the landmarks chosen near the estimate
// are truly far away, min-warping rejects nearly all of them (match ratio above its limit), the
// few it accepts are false, and the estimate runs off the map (family apartment, min-warping,
// session-11 defaults: 3 of 10 runs 20-38 m off, none of them back at the dock). The symptom the
// robot can see is that share of rejected homing results; the cure is a search over the whole
// map: the node whose view matches the current one best (full min-warping search, lowest match
// ratio) tells where the robot is, and its compass how it is turned.

#include <deque>
#include <optional>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/core/random.hpp"
#include "meander/homing/homing_method.hpp"
#include "meander/localization/particle_cloud.hpp"
#include "meander/topomap/topo_metric_map.hpp"

namespace meander::planner {

struct RelocalizationOptions {
  // Measured with min-warping over 10 seeds (docs/RESULTS.md, session 12): family apartment
  // 85.1 -> 85.9 %, docked 6 -> 8 of 10; apartment_a 88.8 -> 89.4 %, 8 of 10 both; studio
  // 91.1 -> 91.7 %, 10 of 10 both. Only with a homing method that gives match ratios.
  bool enabled = true;
  double window = 2.0;            // [m] the homing results of this much travel are judged
  int min_attempts = 8;           // ... when there are at least this many of them
  double lost_valid_share = 0.25; // a search when fewer of them than this were measurements
  double search_spacing = 3.0;    // [m] travel between two searches at least; doubled after a
                                  // search that found no place distinct enough (max_ratio), up
                                  // to max_spacing, and back to this once homing works again or
                                  // a search finds one. Measured: a family-apartment run
                                  // searched every 5 m for 15 minutes with its estimate 0.1 m
                                  // off, among views that match nothing (best ratios 0.76-0.79).
  double max_spacing = 24.0;      // [m]
  double node_spacing = 0.4;      // [m] the search compares with one map node per this
  // ... and of those only the `shortlist` whose rotation-invariant signatures are nearest the
  // current view's (homing/place_signature.hpp); 0: all. A full min-warping search costs 16 ms a
  // node: a family-apartment search over its 450 spaced nodes took 7 s of wall time, and runs
  // made up to 22 of them (session 13).
  int shortlist = 48;
  double max_ratio = 0.6;         // the best match must have a match ratio at most this
  double ratio_margin = 0.1;      // ... and this much below the best within local_radius of the estimate
  double local_radius = 1.0;      // [m]
  double min_jump = 0.5;          // [m] a best match nearer the estimate than this changes nothing
  double position_spread = 0.3;   // [m] the new cloud around the matched node (std per axis)
  double heading_spread = 0.1;    // [rad]

  template <class V>
  void Visit(V& v) {
    v("enabled", enabled, "search the whole map for the current view when homing rejects most landmarks on the way (on; min-warping only)");
    v("window", window, 0.1, 100.0, "travel whose homing results are judged [m] (2)");
    v("min_attempts", min_attempts, 1, 100000, "homing results needed in the window (8)");
    v("lost_valid_share", lost_valid_share, 0.0, 1.0, "a search when fewer of them were measurements (0.25)");
    v("search_spacing", search_spacing, 0.0, 1000.0, "travel between two searches at least [m] (3; doubled after a fruitless one)");
    v("max_spacing", max_spacing, 0.0, 10000.0, "largest spacing after fruitless searches [m] (24)");
    v("node_spacing", node_spacing, 0.05, 10.0, "one map node per this is compared [m] (0.4)");
    v("shortlist", shortlist, 0, 100000, "... and of those the nearest this many by place signature; 0: all (48)");
    v("max_ratio", max_ratio, 0.0, 1.0, "largest match ratio of a place found (0.6)");
    v("ratio_margin", ratio_margin, 0.0, 1.0, "... and this much below the best near the estimate (0.1)");
    v("local_radius", local_radius, 0.0, 100.0, "what counts as near the estimate [m] (1)");
    v("min_jump", min_jump, 0.0, 100.0, "a place found nearer the estimate than this changes nothing [m] (0.5)");
    v("position_spread", position_spread, 0.0, 5.0, "std of the new cloud's position per axis [m] (0.3)");
    v("heading_spread", heading_spread, 0.0, 3.2, "std of the new cloud's heading [rad] (0.1)");
  }
};

// One map node per `spacing` (greedy in id order: deterministic), the nodes a search compares.
std::vector<int> SpacedNodes(const topomap::TopoMetricMap& map, double spacing);

// Of node_ids, the `count` whose views' place signatures are nearest the current view's, nearest
// first (ties by id: deterministic); all of them when count is 0 or not smaller. Nodes without an
// image are left out.
std::vector<int> ShortlistBySignature(const topomap::TopoMetricMap& map, const homing::View& current,
                                      const std::vector<int>& node_ids, int count);

struct PlaceMatch {
  int node_id = -1;
  double ratio = 1.0;    // min-warping's match ratio (lower: more alike)
  double compass = 0.0;  // θ_node − θ_current [rad]
};

// The current view against each node's view, full search (no prediction); invalid results and
// results without a match ratio (the noise model) are left out.
std::vector<PlaceMatch> MatchPlaces(const topomap::TopoMetricMap& map, homing::HomingMethod& homing,
                                    const homing::View& current, const std::vector<int>& node_ids);

// What a search found and decided.
struct RelocalizationDecision {
  std::optional<Pose2> pose;  // where the cloud restarts; std::nullopt: the estimate stays
  int best_node = -1;         // the best match's node (-1: no match)
  double best_ratio = 1.0;    // its match ratio
  double best_local_ratio = 1.0;  // the best within local_radius of the estimate (1: none there)
  double jump_m = 0.0;        // [m] from the estimate to the best match's node
};

// Where the matches put the robot: the pose of the best match's node turned by its compass, when
// it is at most max_ratio, ratio_margin better than every match within local_radius of the
// estimate, and at least min_jump from it.
RelocalizationDecision DecideRelocalization(const topomap::TopoMetricMap& map, const std::vector<PlaceMatch>& matches,
                                            const Pose2& estimate, const RelocalizationOptions& options);

// One search on the way, for the run's record (metrics.json).
struct RelocalizationRecord {
  double time_s = 0.0;
  double valid_share = 0.0;  // of the homing results in the window that set it off
  RelocalizationDecision decision;
};

// A cloud of `num_particles` around `pose` (Gaussian spreads of the options), equal weights.
localization::ParticleCloud CloudAround(const Pose2& pose, int num_particles, const RelocalizationOptions& options,
                                        Rng& rng);

// The symptom: the share of homing results that were measurements over the last `window` of
// travel. No result at all over the window, after there were some, counts as none valid: the
// estimate has left the map, no node is near it any more.
class HomingValidityWindow {
 public:
  explicit HomingValidityWindow(double window) : window_(window) {}
  void Add(double travelled, bool valid);
  // Fewer than min_attempts results in the window (but some): std::nullopt.
  std::optional<double> ValidShare(double travelled, int min_attempts);
  void Clear() { results_.clear(); }

 private:
  double window_;
  std::deque<std::pair<double, bool>> results_;
  std::optional<double> last_result_;  // [m] travelled at the last result ever added
};

}  // namespace meander::planner
