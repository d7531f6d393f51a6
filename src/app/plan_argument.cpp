#include "plan_argument.hpp"

namespace meander::app {

void AddPlanArgument(CLI::App* cmd, PlanArgument& plan) {
  cmd->add_option("PLAN", plan.path,
                  "Floor plan: a .yaml (ROS map_server map or meander vector plan), a HouseExpo .json, or an "
                  "image (.png, .pgm, ...) with --resolution")
      ->required();
  cmd->add_option("--resolution", plan.import.resolution,
                  "Plain image plans only: metres per pixel, (0, 10] (the ipa maps: 0.05)");
  cmd->add_option("--free-above", plan.import.free_above,
                  "Plain image plans only: a pixel is free when its grey value is above this, [0, 255)")
      ->capture_default_str();
  cmd->add_option("--wall-height", plan.import.wall_height,
                  "Wall height [m] of plans that set none (ROS maps without wall_height, HouseExpo, images), [0.2, 50]")
      ->capture_default_str()
      ->check(CLI::Range(0.2, 50.0));
}

world::FloorPlan LoadPlanArgument(const PlanArgument& plan) { return world::LoadFloorPlan(plan.path, plan.import); }

world::FloorPlan LoadPlanArgument(const PlanArgument& plan, const RobotGeometry& robot) {
  world::PlanImportOptions import = plan.import;
  import.dock_clearance = robot.radius();
  import.robot_height = robot.height;
  return world::LoadFloorPlan(plan.path, import);
}

}  // namespace meander::app
