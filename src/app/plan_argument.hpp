#pragma once
// The PLAN argument every command that takes a floor plan shares: a .yaml (ROS map or our vector
// plan), a HouseExpo .json, or an image with --resolution (and --free-above). One place, so every
// command accepts the same files with the same flags and the same error messages.

#include <CLI/CLI.hpp>
#include <string>

#include "meander/core/robot_geometry.hpp"
#include "meander/world/floor_plan.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::app {

struct PlanArgument {
  std::string path;
  world::PlanImportOptions import;
};

// Adds the positional PLAN (required) and --resolution, --free-above, --wall-height.
void AddPlanArgument(CLI::App* cmd, PlanArgument& plan);

// Loads the plan; throws InputError naming the file and field.
world::FloorPlan LoadPlanArgument(const PlanArgument& plan);
// The same, with the dock checked against the configured robot body (radius and height).
world::FloorPlan LoadPlanArgument(const PlanArgument& plan, const RobotGeometry& robot);

}  // namespace meander::app
