#pragma once
// Straight walls beside the edge pass as lines of known direction (an option of the edge pass,
// ApartmentCleanerOptions::edge_wall_axes; not in the paper).
//
// Why: the edge pass that runs right after part 0 (edge_pass_first) has no map nodes to home
// against and corrects only with its range beams against the map it is drawing itself. Its
// heading then drifts with the wheels' noise corner after corner, the loop never sees its start
// again, and the walls it draws at the drifted estimates are the map the later parts are planned
// on (min-warping, session 25: apartment_a passes of 140-150 m ended at their bump limit, the
// belief 9-36 % of the floor). Most apartments' walls are parallel or perpendicular to each
// other (a "Manhattan" world, a common prior of indoor mapping): a straight stretch of wall
// beside the body, seen while the estimate heads within `heading_tolerance` of one of the four
// directions of the dock's wall, is taken to run exactly in that direction. Its line, anchored at
// the stretch's first reading, then corrects the estimate like the first lane's wall (paper §3.4,
// localization/range_correction.hpp): the heading against the axis, the distance against the
// stretch's start. A wall at another angle is never within the tolerance for long, or its
// readings leave the line's gate and start a new stretch, which settles before it corrects.
//
// Robot side: the tracker sees the estimate, the range scan and the odometry travel only.

#include <optional>

#include "meander/core/pose2.hpp"
#include "meander/core/sensor_data.hpp"
#include "meander/localization/range_correction.hpp"
#include "meander/planner/wall_follower.hpp"

namespace meander::planner {

struct AxisWallOptions {
  double heading_tolerance = 0.2;  // [rad] the estimate heads this near an axis of the dock's wall
  double gate = 0.04;              // [m] the side reading this near the stretch's line, else a new stretch
  double settle = 0.3;             // [m] travel along a stretch before its line corrects
  double max_range = 0.5;          // [m] the ±90° side beam sees the wall beside the body this near
};

class AxisWallTracker {
 public:
  // axes_heading [rad]: one of the four axis directions (the dock's heading: part 0 runs along
  // its wall); side: where the followed wall is.
  AxisWallTracker(const AxisWallOptions& options, double axes_heading, WallSide side);

  // One scan at the estimate after `travelled` [m] of the pass: the line to correct this scan
  // against, or nullopt (no straight axis wall beside the body, or its stretch not settled yet).
  std::optional<localization::WallLine> Update(const Pose2& estimate, const RangeScan& scan, double travelled);

  // The beams of `scan` on the wall side, roughly perpendicular to the heading (as the first lane's, §3.4).
  RangeScan WallSideBeams(const RangeScan& scan) const {
    return localization::WallSideBeams(scan, side_ == WallSide::kLeft);
  }

 private:
  AxisWallOptions options_;
  double axes_heading_;
  WallSide side_;
  bool active_ = false;
  int axis_ = 0;               // which of the four axes the stretch runs along
  double start_travel_ = 0.0;  // [m]
  localization::WallLine line_;  // the stretch's axis line: what the estimate is corrected against
  // The stretch's line as the estimate sees it: through the same anchor, in the direction the
  // estimate headed there. A straight wall stays on it whatever the estimate's heading error (a
  // wall seen from a turned estimate is a turned line), so that an error larger than
  // gate / settle does not restart the stretch before it could correct it (session 26: gated on
  // the axis line, 0.3 rad of error left every stretch within 0.3 m, and the heading ran off).
  localization::WallLine seen_;
};

}  // namespace meander::planner
