#pragma once
// The dock every command that runs the robot on a plan shares: --dock x,y,theta, else the plan's
// own dock, else one chosen (eval::ChooseDock), checked to be a collision-free robot position.

#include <string>

#include "meander/core/pose2.hpp"
#include "meander/eval/coverage.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::app {

struct DockChoice {
  Pose2 pose;
  std::string source;  // "--dock", "plan" or "chosen"
};

// flag: the --dock text ("" when not given). Throws InputError naming the flag or the plan's
// dock field when it is malformed or not a collision-free robot position.
DockChoice ResolveDock(const std::string& flag, const world::FloorPlan& plan, const eval::CoverageOptions& coverage);

}  // namespace meander::app
