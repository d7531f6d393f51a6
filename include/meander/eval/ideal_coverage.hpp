#pragma once
// The ideal run (world side, reads the truth on purpose): what a planner that knew the whole
// floor plan and drove without any error would achieve with the same body and port. A yardstick
// for the robot's own runs (`meander ideal PLAN`): how much of their repeated coverage and path
// is the floor's and how much the planner's and the localisation's.
//
// The floor's collision-free robot centres (the cleanable floor's, CoverageOptions) are split
// into boustrophedon cells (planner/boustrophedon_cells); the cells are cleaned one after the
// other, each by its lanes driven back and forth with turns on the spot, in the order and from
// the corners of a tour planned over the cells' shortest ways (planner/mode_tour; on large plans
// the nearest cell next). Transits and lane switches take the cheapest
// way over the collision-free centres, where a metre over floor cleaned once (which the port
// would make repeated) costs 1 + transit_repeat_weight and any other metre 1. Then home. The
// true path is swept by the same port (occupancy::PortCoverage) and accounted exactly as a
// cleaning run (EvaluateCoverage, AttributeRepeats).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/eval/coverage.hpp"
#include "meander/eval/coverage_drawing.hpp"
#include "meander/eval/repeat_causes.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/planner/boustrophedon_cells.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::eval {

struct IdealCoverageOptions {
  // Strips under 0.1 m beside a lane and extra lanes under 0.3 m are left: on the shipped
  // apartments taking them too (0.05 m, 0.1 m) cleaned 1.1-1.9 points more of the floor for
  // 9-13 points more repeated coverage.
  planner::BoustrophedonOptions cells = {0.3, 0.1, 0.3};
  // [deg] lanes along this direction; -1: along the plan's dominant wall direction and across
  // it, whichever repeats less (then: the shorter path; the grid's axes when no direction is
  // dominant).
  double direction_deg = -1.0;
  // Extra cost of a metre of transit over floor cleaned once (the share of the port's square
  // cleaned once), against 1 for any metre: 0 = shortest paths.
  double transit_repeat_weight = 3.0;
  // Plans of at most this many cells get their whole tour planned first (the order of the cells
  // and the corner each is entered at: planner/mode_tour, on shortest ways); larger plans, or 0,
  // take the nearest cell next.
  int tour_cells = 150;
  // How the robot gets from one lane to the next: "turns", the paper's (§4.1: turn on the spot,
  // a lane distance across, turn), or "half_circle", a U-turn of half a lane distance's radius
  // with both lanes cut short by that much (the port's inner end stays put, so nothing of the
  // two lanes is swept again, but the corners beyond the half circle are left): not the
  // paper's, to measure what the lane switch costs.
  std::string lane_switch = "turns";
  double step = 0.02;           // [m] between poses on straight stretches
  double turn_step_deg = 5.0;   // [deg] between poses in turns on the spot
  double speed = 0.1;           // [m/s] forward (the lane speed v0, paper §4.2)
  double turn_rate = 0.6472;    // [rad/s] on the spot (wheels +-0.1 m/s at 0.1545 m, §4.1)

  template <class V>
  void Visit(V& v) {
    cells.Visit(v);
    v("direction_deg", direction_deg, -1.0, 180.0,
      "lanes along this direction [deg]; -1: the dominant wall direction or across it, whichever repeats less");
    v("transit_repeat_weight", transit_repeat_weight, 0.0, 100.0,
      "extra cost of a transit metre over floor cleaned once (0: shortest paths)");
    v("tour_cells", tour_cells, 0, 100000, "plans of at most this many cells get their tour planned first (0: nearest cell next)");
    v("lane_switch", lane_switch, {"turns", "half_circle"},
      "from lane to lane: the paper's turn, switch, turn, or a half circle (not the paper's)");
    v("step", step, 0.001, 0.1, "pose spacing on straight stretches [m]");
    v("turn_step_deg", turn_step_deg, 0.5, 45.0, "pose spacing in turns on the spot [deg]");
    v("speed", speed, 0.01, 2.0, "forward speed for the time estimate [m/s]");
    v("turn_rate", turn_rate, 0.01, 10.0, "turn rate on the spot for the time estimate [rad/s]");
  }
};

struct IdealCoverageRun {
  CleanableFloor floor;
  std::unique_ptr<occupancy::PortCoverage> cleaned;  // the true path's passes
  CoverageReport report;
  RepeatBreakdown repeat_causes;    // cells are the parts; transits between cells the transits
  std::vector<PathStretch> path;    // part = cell index (its lanes and lane switches), or transit
  double direction = 0.0;           // [rad] the lanes' direction used
  int cells = 0, lanes = 0;
  int cells_unreached = 0;          // cells no way led to (none on a connected floor)
  // [m] the planned tour's ways between cells (shortest, dock to dock), and the nearest-first
  // order's before the tour's moves improved it (0: no tour planned)
  double tour_length_m = 0.0, greedy_tour_length_m = 0.0;
  double path_length_m = 0.0, transit_length_m = 0.0;
  double lane_length_m = 0.0;       // of that, along the lanes (the rest of the cells' path: lane switches)
  double turn_angle_rad = 0.0;
  double time_s = 0.0;              // path / speed + turns / turn_rate
};

// progress(share done 0..1) is called as cells are finished (may be empty).
IdealCoverageRun RunIdealCoverage(const world::FloorPlan& plan, const Pose2& dock, const CoverageOptions& coverage,
                                  const IdealCoverageOptions& options,
                                  const std::function<void(double)>& progress = {});

}  // namespace meander::eval
