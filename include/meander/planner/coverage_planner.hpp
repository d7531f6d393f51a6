#pragma once
// Plans the whole uncleaned floor of the robot's belief as a CoveragePlan: rooms (planner/
// room_segmentation), per room the dominant direction of its own walls (occupancy/wall_axis),
// per room boustrophedon cells along it (planner/boustrophedon_cells), one tour over all cells
// from the robot to the dock (planner/cell_tour), a first lane without a map node beside it
// (the paper's §10.1: every lane has a previous lane to home against) made dear in the tour.
// Pure: the same belief gives the same plan. Robot side.

#include <Eigen/Core>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/planner/coverage_plan.hpp"
#include "meander/planner/room_segmentation.hpp"

namespace meander::planner {

struct CoveragePlannerOptions {
  // [m] extra tour cost of entering a cell at a first lane no map node lies beside (within a lane
  // distance and border_tolerance): such a lane runs on odometry until its own nodes exist.
  double unadjoined_cost = 5.0;
  double border_tolerance = 0.1;  // [m] how far beyond a lane distance a node still borders a lane
  // Each room's lanes along its own dominant wall direction, or the one across it when that sweeps
  // the room with fewer lanes (false: every room along fallback_direction).
  bool room_directions = true;
  // [m] the cost of one lane more when choosing between a room's two directions (its turns and
  // the lane ends it sweeps twice).
  double lane_cost = 0.6;
  // [rad] a room whose own wall direction is within this of the whole belief's takes the belief's.
  double axis_snap = 0.09;
  RoomSegmentationOptions rooms;  // the `rooms` section (set by the cleaner)

  template <class V>
  void Visit(V& v) {
    v("unadjoined_cost", unadjoined_cost, 0.0, 1000.0,
      "tour cost of a cell entered at a first lane with no map node beside it [m] (5, §10.1)");
    v("border_tolerance", border_tolerance, 0.0, 1.0, "a node this far beyond a lane distance still borders a first lane [m] (0.1)");
    v("room_directions", room_directions, "lanes along each room's own walls (false: one direction for all)");
    v("lane_cost", lane_cost, 0.0, 100.0, "cost of one lane more when choosing a room's direction [m] (0.6)");
    v("axis_snap", axis_snap, 0.0, 0.785, "a room's wall direction this close to the whole belief's takes the belief's [rad] (0.09)");
  }
};

// What the plan is made from: the robot's own maps.
struct CoveragePlanInput {
  const occupancy::OccupancyGrid2D* belief = nullptr;  // the occupancy map's 2-D view
  const occupancy::PortCoverage* cleaned = nullptr;    // what the robot believes it cleaned
  std::vector<Eigen::Vector2d> nodes;                  // map node position estimates
  // The edge pass's trail along the walls when it closed its loop (may be empty): the floor inside
  // it is inside the walls even where the belief's walls have gaps.
  std::vector<Eigen::Vector2d> wall_trail;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();     // the robot's estimate
  Eigen::Vector2d end = Eigen::Vector2d::Zero();       // the dock
  double fallback_direction = 0.0;  // [rad] lanes of rooms without a dominant wall direction
  double clearance = 0.2;           // [m] a lane centre keeps this from every occupied cell
  double way_clearance = 0.2;       // [m] the ways between cells keep this (at most `clearance`)
  double lane_distance = 0.3;       // [m]
  double port_width = 0.3;          // [m]
  double edge_strip = 0.1;          // [m] BoustrophedonOptions::edge_strip
  double min_lane_length = 0.2;     // [m] BoustrophedonOptions::edge_min_length
};

CoveragePlan PlanCoverage(const CoveragePlanInput& input, const CoveragePlannerOptions& options = {});

// The lanes of a tour step as they are driven (DrivenLanes of its cell at its corner).
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> StepLanes(const CoveragePlan& plan, const PlannedStep& step);

}  // namespace meander::planner
