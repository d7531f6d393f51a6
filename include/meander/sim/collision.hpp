#pragma once
// Collision of the round robot body with the true world: any cell whose matter reaches below the
// body's top (FloorPlan::BlocksBelow) and whose square touches the disk. Cells outside the grid
// count as blocking, so the robot can never leave the plan.

#include <Eigen/Core>

#include "meander/world/floor_plan.hpp"

namespace meander::sim {

// True when the disk (centre, radius) overlaps a cell that blocks below `body_height`.
bool DiskCollides(const world::FloorPlan& plan, const Eigen::Vector2d& centre, double radius,
                  double body_height);

}  // namespace meander::sim
