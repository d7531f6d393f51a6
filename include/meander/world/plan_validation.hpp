#pragma once
// Checks every loaded plan must pass (DESIGN.md §6): some free floor, and a dock the robot can
// stand on — inside the map, on a free cell, no obstacle below the robot's top within the robot's
// radius. Loaders call these; a failure is an InputError naming the file and the field.

#include <string>

#include "meander/world/floor_plan.hpp"

namespace meander::world {

struct PlanValidationOptions {
  double dock_clearance = 0.165;  // [m] robot radius (paper §5.1: diameter 0.33)
  double robot_height = 0.10;     // [m] robot top (§5.1); furniture higher than this is passable
};

// InputError(file, "image"/"rooms", "no free space ...") when the plan has no free cell.
void RequireFreeSpace(const FloorPlan& plan, const std::string& file, const std::string& field);
// InputError(file, "dock", ...) when the pose is off the map or the robot there would overlap an obstacle.
void ValidateDock(const FloorPlan& plan, const Pose2& dock, const std::string& file,
                  const PlanValidationOptions& options = {});

}  // namespace meander::world
