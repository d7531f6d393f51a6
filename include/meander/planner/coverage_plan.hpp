#pragma once
// The whole floor's cleaning as a plan (issue 36): the rooms of the robot's belief, each room's
// uncleaned floor as boustrophedon cells with lanes along that room's own walls, and one tour
// over all cells. A value: the coverage planner (planner/coverage_planner) makes it, the
// cleaner's executor drives it cell by cell, and the outputs draw it (plan.png, plan.json).
// Robot side: everything in it comes from the belief, never the truth.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"
#include "meander/planner/boustrophedon_cells.hpp"

namespace meander::planner {

struct PlannedRoom {
  double direction = 0.0;   // [rad] the lanes' direction (its walls', or the other of the two axes)
  bool own_walls = false;   // a wall direction was found (its own, or the whole belief's near it); false: the fallback
  double area_m2 = 0.0;     // known-free floor of the room
  double open_m2 = 0.0;     // of that, centres the plan may sweep (not cleaned yet, the body fits)
};

struct PlannedCell {
  int room = -1;
  BoustrophedonCell cell;
};

struct PlannedStep {
  size_t cell = 0;          // into CoveragePlan::cells
  int corner = 0;           // entry corner (DrivenLanes)
  bool adjoins_map = false; // the first lane has a map node within a lane distance beside it (§10.1)
};

struct CoveragePlan {
  occupancy::GridGeometry geometry;
  std::vector<int> room_label;   // per grid cell: the room, -1 off the known-free floor
  std::vector<PlannedRoom> rooms;
  std::vector<PlannedCell> cells;
  std::vector<PlannedStep> tour;  // every reachable cell once, start to end
  double tour_length_m = 0.0;     // the ways between cells (start to end)
  double lane_length_m = 0.0;     // the lanes of the cells on the tour
  int unreachable_cells = 0;      // cells with lanes that no way from the start reaches

  bool empty() const { return tour.empty(); }
};

}  // namespace meander::planner
