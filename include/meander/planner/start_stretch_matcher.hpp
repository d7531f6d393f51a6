#pragma once
// Recognising the stretch of wall a loop started on, by its views (not in the paper; the loop
// closure of the edge pass run before the parts, docs/RESULTS.md session 26). Robot side: only
// the robot's own images and pose estimates.
//
// The edge pass starts at the dock beside a wall and follows the walls, the wall always on the
// same side, at the same few millimetres of clearance, until it is back. Coming back it drives
// along the very line it started on: its views there differ from the ones it took on the way out
// by a centimetre of position and a few degrees of heading, while views 0.2 m apart along the
// same wall already differ clearly. So the matcher keeps a view every `spacing` over the first
// metre of the pass (after `begin`, where the follower has settled onto the wall), and the scale
// of "somewhere else": the median distance of reference views `baseline_offset` apart. Later,
// whenever the estimate is within reach of the stretch (the estimate drifts: a radius that grows
// with the travel), the current view is compared with each reference (homing/
// shifted_view_distance.hpp). A distance below `accept` x the scale is a candidate; the best
// candidate is confirmed when the next check is no better (the body has passed it). Its pose is
// the reference's pose, a fraction of the spacing on toward the next-best neighbour and turned by
// the compass of the match: where the robot truly was by the start's own estimate, to which the
// loop's drift is then corrected (planner/loop_correction.hpp).

#include <cstddef>
#include <optional>
#include <vector>

#include "meander/core/panorama.hpp"
#include "meander/core/pose2.hpp"

namespace meander::planner {

struct StartStretchOptions {
  double begin = 0.3;            // [m] of the pass before the first reference view
  double length = 1.0;           // [m] of the pass with reference views
  double spacing = 0.05;         // [m] between reference views
  int max_shift = 8;             // [columns] heading difference searched (8 deg at 1 deg a column)
  double baseline_offset = 0.2;  // [m] reference views this far apart give the scale of "elsewhere"
  double accept = 0.5;           // a candidate: distance at most this share of the scale
  double min_travel = 4.0;       // [m] of the pass before the stretch is looked for
  double search_radius = 1.0;    // [m] the estimate within this of the stretch's first view ...
  double search_growth = 0.15;   // ... plus this share of the travel (the drift's reach)
  double check_spacing = 0.05;   // [m] of travel between two checks
  // [m] when the estimate says the loop is closed but the views have not matched yet, the pass
  // goes on for the reach (as above) at most this far: the estimate may be ahead of the body.
  double max_wait = 4.0;
  // The particle cloud after a match, around the corrected estimate: the match places the body
  // to about a centimetre across the wall and half a spacing along it.
  double position_spread = 0.03;  // [m] std per axis
  double heading_spread = 0.02;   // [rad]

  template <class V>
  void Visit(V& v) {
    v("begin", begin, 0.0, 10.0, "travel of the pass before the first reference view [m] (0.3)");
    v("length", length, 0.05, 10.0, "travel with reference views [m] (1)");
    v("spacing", spacing, 0.01, 1.0, "travel between reference views [m] (0.05)");
    v("max_shift", max_shift, 0, 90, "heading difference searched [image columns] (8)");
    v("baseline_offset", baseline_offset, 0.02, 5.0, "reference views this far apart give the scale of elsewhere [m] (0.2)");
    v("accept", accept, 0.01, 1.0, "a match: distance at most this share of that scale (0.5)");
    v("min_travel", min_travel, 0.0, 1000.0, "travel before the start stretch is looked for [m] (4)");
    v("search_radius", search_radius, 0.0, 100.0, "the estimate within this of the stretch [m] (1) ...");
    v("search_growth", search_growth, 0.0, 10.0, "... plus this share of the travel (0.15)");
    v("check_spacing", check_spacing, 0.005, 1.0, "travel between two checks [m] (0.05)");
    v("max_wait", max_wait, 0.0, 100.0, "the estimate back at the start, no match yet: go on at most this far [m] (4)");
    v("position_spread", position_spread, 0.0, 5.0, "std of the cloud's position per axis after a match [m] (0.03)");
    v("heading_spread", heading_spread, 0.0, 3.2, "std of the cloud's heading after a match [rad] (0.02)");
  }
};

// A confirmed match.
struct StretchMatch {
  size_t record = 0;       // the caller's record index given with the matching view
  Pose2 pose;              // where the robot was then, by the stretch's estimates
  int reference = -1;      // the nearest reference view
  double distance = 0.0;   // its view distance [grey levels]
  double scale = 0.0;      // the stretch's scale of "elsewhere" [grey levels]
  double travelled = 0.0;  // [m] of the pass at the match
};

// How a loop closure went, for the run's record (metrics.json edge_loop_*).
struct LoopClosureRecord {
  int references = 0;            // reference views kept (0: not run, or no images)
  bool matched = false;          // the start stretch was recognised
  double match_travel_m = 0.0;   // [m] of the pass at the match
  double best_share = -1.0;      // the best view distance / scale of any check (-1: no check)
  double correction_m = 0.0;     // [m] how far the estimate moved at the match
  double correction_rad = 0.0;   // [rad] how far it turned
};

class StartStretchMatcher {
 public:
  explicit StartStretchMatcher(const StartStretchOptions& options) : options_(options) {}

  // Whether a view is wanted at this travel and estimate (recording, or a check within reach).
  bool WantsView(double travelled, const Pose2& estimate) const;
  // One view (taken at `estimate` after `travelled` of the pass; `record` is handed back in the
  // match). Recorded, compared, or ignored as WantsView says. A confirmed match, once.
  std::optional<StretchMatch> Add(const Panorama& image, const Pose2& estimate, double travelled, size_t record);

  int references() const { return int(references_.size()); }
  bool matched() const { return matched_; }
  // [m] how far the estimate may be off after `travelled` of the pass: search_radius +
  // search_growth x travelled.
  double Reach(double travelled) const { return options_.search_radius + options_.search_growth * travelled; }
  double max_wait() const { return options_.max_wait; }
  double scale() const { return scale_; }
  // The smallest distance / scale of any check so far (-1 before any): how near it came.
  double best_share() const { return best_share_; }

 private:
  struct Reference {
    Panorama image;
    Pose2 pose;
  };
  void FinishRecording();

  StartStretchOptions options_;
  std::vector<Reference> references_;
  double next_reference_ = -1.0;  // [m] travel of the next reference view (< 0: not started)
  bool recorded_ = false;
  double scale_ = 0.0;
  double next_check_ = 0.0;
  std::optional<StretchMatch> candidate_;
  bool matched_ = false;
  double best_share_ = -1.0;
};

}  // namespace meander::planner
