#pragma once
// A floor plan as a picture (`meander show`, and the background of trajectory and coverage plots):
// floor white, walls dark grey, unknown (outside) light grey, furniture that blocks the robot shaded
// brown by its height, parts the robot passes under (table and chair tops) light blue, the dock as
// the robot's outline with a heading arrow, a 1 m scale bar and a legend.

#include "meander/io/canvas.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::world {

struct PlanDrawOptions {
  double px_per_metre = 0.0;   // 0 = one pixel per cell, clamped to [20, 100] px/m (small maps: ~400 px across)
  double margin = 0.3;         // [m] around the grid
  double robot_radius = 0.165; // [m] dock outline (paper §5.1)
  double robot_height = 0.10;  // [m] furniture reaching below this blocks the robot (§5.1)
  bool legend = true;
};

io::Canvas DrawFloorPlan(const FloorPlan& plan, const PlanDrawOptions& options = {});

// Pixels per metre DrawFloorPlan will use for this plan.
double PlanPixelsPerMetre(const FloorPlan& plan, const PlanDrawOptions& options = {});

}  // namespace meander::world
