#pragma once
// Our authored floor plans (docs/FLOORPLANS.md): a YAML of room polygons, door openings and extra
// walls in metres, rasterised finely enough for centimetre range sensing (≤ 0.02 m, issue 2).
//
//   rooms:  free floor (rectangles or polygons). Rooms are drawn with a gap between them; the gap
//           is the wall.
//   doors:  rectangles of floor cut through the wall between two rooms.
//   walls:  extra straight walls {from, to, thickness} (partitions, a kitchen niche).
// Walls are derived: every cell within `wall_thickness` (Chebyshev distance) of the floor that is
// not floor itself becomes occupied; cells further out stay unknown (outside the apartment). Both
// are solid from 0 to wall_height. Plus the extension keys (name, wall_height, texture, furniture, dock).

#include <string>

#include "meander/world/floor_plan.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {

FloorPlan LoadVectorPlan(const std::string& yaml_path, const PlanImportOptions& options = {});

// Marks every non-free cell within `thickness` (Chebyshev distance, in whole cells) of a free cell as
// occupied; others unchanged. Shared by the vector-plan and HouseExpo rasterisers.
void GrowWallsAroundFloor(FloorPlan& plan, double thickness);

}  // namespace meander::world
