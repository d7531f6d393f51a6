#include "dock_argument.hpp"

#include <cstdio>

#include "meander/core/angles.hpp"
#include "fixed_format.hpp"
#include "meander/core/error.hpp"

namespace meander::app {
namespace {

Pose2 ParseDock(const std::string& s) {
  double x = 0, y = 0, th = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%lf,%lf,%lf%c", &x, &y, &th, &tail) != 3)
    throw InputError("command line", "--dock", "'" + s + "' is not x,y,theta (metres, metres, radians)");
  return {x, y, WrapAngle(th)};
}

}  // namespace

DockChoice ResolveDock(const std::string& flag, const world::FloorPlan& plan, const eval::CoverageOptions& coverage) {
  DockChoice d;
  d.source = "--dock";
  if (!flag.empty()) {
    d.pose = ParseDock(flag);
  } else if (plan.dock) {
    d.pose = *plan.dock;
    d.source = "plan";
  } else {
    const auto chosen = eval::ChooseDock(plan, coverage);
    if (!chosen) throw InputError(plan.source, "", "no collision-free position for the robot anywhere on the plan");
    d.pose = *chosen;
    d.source = "chosen";
  }
  const eval::CleanableFloor f = eval::ComputeCleanableFloor(plan, d.pose, coverage);
  if (!f.dock_reachable && f.cleanable_cells == 0)
    throw InputError(d.source == "plan" ? plan.source : "command line", d.source == "plan" ? "dock" : "--dock",
                     "the dock (" + Fixed(d.pose.x, 3) + ", " + Fixed(d.pose.y, 3) + ") is not a collision-free robot position");
  return d;
}

}  // namespace meander::app
